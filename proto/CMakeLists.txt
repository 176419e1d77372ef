# proto targets are added by the foundation
