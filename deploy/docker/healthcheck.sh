#!/bin/sh
# The image's HEALTHCHECK, for whichever negrasp service the container runs: asks grpc.health.v1
# on the port that service listens on, so `docker run IMAGE negrasp-sampler --listen=0.0.0.0:7301`
# is probed on 7301, not on the gateway's 7000. The port is, in order:
#   1. $NEGRASP_GRPC_PORT, when set (per container: `docker run -e NEGRASP_GRPC_PORT=7301 ...`);
#   2. the port of the last --listen=HOST:PORT (or --listen HOST:PORT) on the command line of the
#      container's main process, or in a --flagfile it names;
#   3. 7000, the gateway's port in the image's default command.
# NEGRASP_CMDLINE names the NUL-separated command line to read (default /proc/1/cmdline; the
# deploy test points it at a file). POSIX sh + tr + awk: all in debian:bookworm-slim.
set -eu

cmdline="${NEGRASP_CMDLINE:-/proc/1/cmdline}"

listen_port() {
  # stdin: one argument per line. Prints the port of the last --listen seen, or nothing.
  awk '
    prev == "--listen" || prev == "-listen" { v = $0 }
    /^--?listen=/ { v = $0; sub(/^--?listen=/, "", v) }
    { prev = $0 }
    END { if (v != "") { n = split(v, a, ":"); print a[n] } }'
}

flagfiles() {
  awk '/^--?flagfile=/ { v = $0; sub(/^--?flagfile=/, "", v); gsub(",", "\n", v); print v }'
}

port="${NEGRASP_GRPC_PORT:-}"
if [ -z "$port" ] && [ -r "$cmdline" ]; then
  args=$(tr '\0' '\n' < "$cmdline")
  port=$(printf '%s\n' "$args" | listen_port)
  if [ -z "$port" ]; then
    for f in $(printf '%s\n' "$args" | flagfiles); do
      if [ -r "$f" ]; then
        p=$(listen_port < "$f")
        if [ -n "$p" ]; then port=$p; fi
      fi
    done
  fi
fi
exec negrasp-cli health --target="127.0.0.1:${port:-7000}" --timeout_s=3
