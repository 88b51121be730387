#!/usr/bin/env bash
# Ed25519 figures of the chain library next to OpenSSL's own, on this machine, in one run:
#   test/bench/chain_bench.sh [BUILD_DIR]   (default: build)
# bench_chain goes through the EVP API as the nodes do (a new EVP_MD_CTX per signature, a new
# EVP_PKEY per verification); `openssl speed` reuses its contexts, so it is the upper bound.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../../build}"
bin="$build/test/bench/bench_chain"
if [[ ! -x "$bin" ]]; then
    echo "chain_bench.sh: $bin not found; build it with: cmake --build $build --target bench_chain" >&2
    exit 1
fi
echo "== bench_chain"
"$bin"
echo
echo "== openssl speed -seconds 2 ed25519 ($(openssl version))"
openssl speed -seconds 2 ed25519 2>/dev/null | tail -n 3
