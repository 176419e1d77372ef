#!/usr/bin/env bash
# Makes a throwaway PKI for the local launcher and the tests (never for production):
#   ca.pem / ca.key                 signs every server certificate (CN/SAN localhost, 127.0.0.1)
#   server.pem / server.key         one certificate all local services present
#   client-ca.pem                   signs the gateway's client certificate; workers with mTLS
#                                   trust only this CA, so only the gateway gets in
#   gateway-client.pem / .key       the gateway's client certificate
#   rogue-client.pem / .key         signed by an unrelated CA (tests: must be refused)
#   tokens.txt                      one bearer token for the gateway's --auth_tokens_file
#
#   scripts/make-test-certs.sh OUT_DIR
set -euo pipefail
out="${1:?usage: make-test-certs.sh OUT_DIR}"
mkdir -p "$out"
cd "$out"
days=30
subj() { echo "/O=negrasp-test/CN=$1"; }

openssl req -x509 -newkey rsa:2048 -nodes -days "$days" -keyout ca.key -out ca.pem \
  -subj "$(subj negrasp-test-ca)" 2>/dev/null
openssl req -x509 -newkey rsa:2048 -nodes -days "$days" -keyout client-ca.key -out client-ca.pem \
  -subj "$(subj negrasp-test-client-ca)" 2>/dev/null
openssl req -x509 -newkey rsa:2048 -nodes -days "$days" -keyout rogue-ca.key -out rogue-ca.pem \
  -subj "$(subj rogue-ca)" 2>/dev/null

sign() {  # name signer-prefix subject-cn extfile-contents
  local name=$1 signer=$2 cn=$3 ext=$4
  openssl req -newkey rsa:2048 -nodes -keyout "$name.key" -out "$name.csr" \
    -subj "$(subj "$cn")" 2>/dev/null
  printf '%s\n' "$ext" >"$name.ext"
  openssl x509 -req -in "$name.csr" -CA "$signer.pem" -CAkey "$signer.key" -CAcreateserial \
    -days "$days" -out "$name.pem" -extfile "$name.ext" 2>/dev/null
  rm -f "$name.csr" "$name.ext"
}
sign server ca localhost "subjectAltName=DNS:localhost,IP:127.0.0.1
extendedKeyUsage=serverAuth"
sign gateway-client client-ca negrasp-gateway "extendedKeyUsage=clientAuth"
sign rogue-client rogue-ca rogue "extendedKeyUsage=clientAuth"
head -c 24 /dev/urandom | od -An -tx1 | tr -d ' \n' >tokens.txt
echo >>tokens.txt
chmod 600 ./*.key tokens.txt
echo "test PKI written to $out"
