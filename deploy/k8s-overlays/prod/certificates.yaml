# cert-manager: one CA Issuer (the key pair in Secret negrasp-ca) and a certificate per service,
# valid for its Service names and 127.0.0.1 (the exec probes), usable as server and client
# certificate. cert-manager writes tls.crt, tls.key and ca.crt into negrasp-<service>-tls.
apiVersion: cert-manager.io/v1
kind: Issuer
metadata:
  name: negrasp-ca
spec:
  ca:
    secretName: negrasp-ca
---
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: negrasp-gateway
spec:
  secretName: negrasp-gateway-tls
  duration: 2160h
  renewBefore: 360h
  commonName: negrasp-gateway
  dnsNames:
  - negrasp-gateway
  - negrasp-gateway.negrasp.svc
  - negrasp-gateway.negrasp.svc.cluster.local
  ipAddresses:
  - 127.0.0.1
  usages:
  - server auth
  - client auth
  - digital signature
  - key encipherment
  privateKey:
    algorithm: ECDSA
    size: 256
    rotationPolicy: Always
  issuerRef:
    name: negrasp-ca
    kind: Issuer
---
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: negrasp-parser
spec:
  secretName: negrasp-parser-tls
  duration: 2160h
  renewBefore: 360h
  commonName: negrasp-parser
  dnsNames:
  - negrasp-parser
  - negrasp-parser.negrasp.svc
  - negrasp-parser.negrasp.svc.cluster.local
  ipAddresses:
  - 127.0.0.1
  usages:
  - server auth
  - client auth
  - digital signature
  - key encipherment
  privateKey:
    algorithm: ECDSA
    size: 256
    rotationPolicy: Always
  issuerRef:
    name: negrasp-ca
    kind: Issuer
---
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: negrasp-grounding
spec:
  secretName: negrasp-grounding-tls
  duration: 2160h
  renewBefore: 360h
  commonName: negrasp-grounding
  dnsNames:
  - negrasp-grounding
  - negrasp-grounding.negrasp.svc
  - negrasp-grounding.negrasp.svc.cluster.local
  ipAddresses:
  - 127.0.0.1
  usages:
  - server auth
  - client auth
  - digital signature
  - key encipherment
  privateKey:
    algorithm: ECDSA
    size: 256
    rotationPolicy: Always
  issuerRef:
    name: negrasp-ca
    kind: Issuer
---
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: negrasp-sampler
spec:
  secretName: negrasp-sampler-tls
  duration: 2160h
  renewBefore: 360h
  commonName: negrasp-sampler
  dnsNames:
  - negrasp-sampler
  - negrasp-sampler.negrasp.svc
  - negrasp-sampler.negrasp.svc.cluster.local
  - negrasp-sampler-headless.negrasp.svc
  - negrasp-sampler-headless.negrasp.svc.cluster.local
  ipAddresses:
  - 127.0.0.1
  usages:
  - server auth
  - client auth
  - digital signature
  - key encipherment
  privateKey:
    algorithm: ECDSA
    size: 256
    rotationPolicy: Always
  issuerRef:
    name: negrasp-ca
    kind: Issuer
---
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: negrasp-physics
spec:
  secretName: negrasp-physics-tls
  duration: 2160h
  renewBefore: 360h
  commonName: negrasp-physics
  dnsNames:
  - negrasp-physics
  - negrasp-physics.negrasp.svc
  - negrasp-physics.negrasp.svc.cluster.local
  - negrasp-physics-headless.negrasp.svc
  - negrasp-physics-headless.negrasp.svc.cluster.local
  ipAddresses:
  - 127.0.0.1
  usages:
  - server auth
  - client auth
  - digital signature
  - key encipherment
  privateKey:
    algorithm: ECDSA
    size: 256
    rotationPolicy: Always
  issuerRef:
    name: negrasp-ca
    kind: Issuer
