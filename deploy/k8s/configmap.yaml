# absl flagfiles shared by the services (--flagfile=/etc/negrasp/<file>): the tuning knobs an
# operator changes without editing a Deployment. The addresses stay in each Deployment's args.
# tests/deploy/deploy_config_test.py checks every flag here against the binaries that read it.
apiVersion: v1
kind: ConfigMap
metadata:
  name: negrasp-flags
  labels:
    app.kubernetes.io/part-of: negrasp
data:
  common.flags: |
    --max_message_bytes=67108864
    --drain_timeout_ms=10000
    --max_inflight=64
    --log_requests=true
  gateway.flags: |
    --stage_attempts=3
    --stream_concurrency=8
  # The parser answers with its rule backend unless an OpenAI-compatible LLM is configured
  # (llama.cpp, vLLM, Ollama). To use one, uncomment and edit; the API key comes from the
  # optional Secret negrasp-llm (key api-key) through $NEGRASP_LLM_API_KEY, never a flag.
  parser.flags: |
    # --llm_base_url=http://llm.negrasp.svc.cluster.local:8000/v1
    # --llm_model=Qwen2.5-7B-Instruct
    # --llm_flavor=vllm
    --llm_timeout_ms=20000
    --llm_max_attempts=3
    --llm_cache_size=1024
