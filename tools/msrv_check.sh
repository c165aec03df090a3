#!/usr/bin/env bash
# What can be checked of the declared rust-version with one (newer) toolchain installed:
#
# 1. the library's dependencies, every optional one included, resolved the way a user on the
#    declared Rust resolves them (CARGO_RESOLVER_INCOMPATIBLE_RUST_VERSIONS=fallback, in a copy
#    of the manifest without dev-dependencies), each against its own declared rust-version (or
#    its edition's first release when it declares none);
# 2. that clippy's `incompatible_msrv` lint, which CI's `cargo clippy -D warnings` relies on to
#    reject std APIs newer than rust-version, really fires here (a probe crate that calls
#    `Option::is_none_or`, stable since 1.82).
#
# Not checked: language features newer than rust-version (only an old toolchain sees those),
# and the dev-dependencies (tests, examples and benches need current stable; see the README).
set -euo pipefail
cd "$(dirname "$0")/.."

ours=$(sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)
[ -n "$ours" ] || { echo "msrv_check: no rust-version in Cargo.toml" >&2; exit 1; }

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/lib/src" "$scratch/probe/src"
python3 tools/msrv_check.py library-manifest Cargo.toml >"$scratch/lib/Cargo.toml"
: >"$scratch/lib/src/lib.rs"
(
    cd "$scratch/lib"
    CARGO_RESOLVER_INCOMPATIBLE_RUST_VERSIONS=fallback cargo generate-lockfile --quiet
    cargo metadata --format-version 1 --all-features --locked
) | python3 tools/msrv_check.py report "$ours"

probe_since=1.82
if [ "$(printf '%s\n%s\n' "$ours" "$probe_since" | sort -V | head -n 1)" = "$probe_since" ]; then
    echo "msrv_check: rust-version $ours is not below the probe's $probe_since: pick a newer std API" \
        "for the probe in tools/msrv_check.sh" >&2
    exit 1
fi
cat >"$scratch/probe/Cargo.toml" <<TOML
[package]
name = "msrv-probe"
version = "0.0.0"
edition = "2021"
rust-version = "$ours"
TOML
cat >"$scratch/probe/src/lib.rs" <<'RUST'
//! Uses a std API newer than the probe's rust-version.
/// True when nothing or something small is there.
pub fn small_or_none(x: Option<u8>) -> bool {
    x.is_none_or(|v| v < 10)
}
RUST
if (cd "$scratch/probe" && CARGO_TARGET_DIR="$scratch/target" cargo clippy --quiet --lib -- -D clippy::incompatible_msrv) \
    >"$scratch/clippy.log" 2>&1; then
    echo "msrv_check: clippy accepted Option::is_none_or (1.82) under rust-version $ours:" \
        "incompatible_msrv does not protect the declared MSRV" >&2
    exit 1
fi
grep -q 'incompatible_msrv' "$scratch/clippy.log" || { cat "$scratch/clippy.log" >&2; exit 1; }
echo "msrv_check: clippy's incompatible_msrv fires for a 1.82 API under rust-version $ours"
