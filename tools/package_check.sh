#!/usr/bin/env bash
# The published crate: what it holds, that it builds on its own, and its size.
#
# Rules instead of a frozen list, so a new source file needs no second edit: every packaged file
# must be one of ours under MIT OR Apache-2.0 (the library source, docs/*.md, which the doctests
# include, the manifest, the README, the CHANGELOG, the two licences), the required ones must be
# there, no git-tracked library source or doc page may be left out, `cargo package` may warn only about the test/bench/example targets it drops,
# and the .crate must stay within MAX_CRATE_BYTES. Data under other licences (the CC-BY-4.0
# BROAD sample) stays in the repository.
set -euo pipefail
cd "$(dirname "$0")/.."

MAX_CRATE_BYTES=$((300 * 1024))
fail=0
complain() { echo "package_check: $*" >&2; fail=1; }

log=$(mktemp)
trap 'rm -f "$log"' EXIT

# Cargo adds .cargo_vcs_info.json (only in a git checkout), Cargo.toml.orig and Cargo.lock itself.
if ! all=$(cargo package -p attitude --list --allow-dirty 2>"$log"); then
    cat "$log" >&2
    echo "package_check: cargo package --list failed" >&2
    exit 1
fi
list=$(grep -vx '.cargo_vcs_info.json' <<<"$all" | sort || true)

while IFS= read -r file; do
    case "$file" in
        Cargo.toml | Cargo.toml.orig | Cargo.lock) ;;
        README.md | CHANGELOG.md | LICENSE-MIT | LICENSE-APACHE) ;;
        src/*.rs | docs/*.md) ;;
        *) complain "'$file' would be published; only the library, its docs, manifest, README, CHANGELOG and licences ship (edit include in Cargo.toml)" ;;
    esac
done <<<"$list"

for required in Cargo.toml README.md CHANGELOG.md LICENSE-MIT LICENSE-APACHE src/lib.rs; do
    grep -qx "$required" <<<"$list" || complain "'$required' is missing from the package"
done

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    while IFS= read -r src; do
        grep -qx "$src" <<<"$list" || complain "'$src' is tracked but not packaged"
    done < <(git ls-files 'src/*.rs' 'docs/*.md')
fi

# Builds the packaged crate on its own (the verify step), so a file the library needs but the
# include list forgets fails here rather than on crates.io.
if ! cargo package -p attitude --allow-dirty >"$log" 2>&1; then
    cat "$log" >&2
    complain "cargo package (with verification) failed"
fi
unexpected=$(grep '^warning' "$log" | grep -v 'is not included in the published package' || true)
[ -z "$unexpected" ] || complain "cargo package warns: $unexpected"

read -r version target_dir < <(cargo metadata --no-deps --format-version 1 | python3 -c '
import json, sys
metadata = json.load(sys.stdin)
package = next(p for p in metadata["packages"] if p["name"] == "attitude")
print(package["version"], metadata["target_directory"])')
crate="$target_dir/package/attitude-$version.crate"
if [ -f "$crate" ]; then
    bytes=$(wc -c <"$crate")
    files=$(wc -l <<<"$list")
    echo "package_check: $files files, $crate is $bytes bytes (limit $MAX_CRATE_BYTES)"
    [ "$bytes" -le "$MAX_CRATE_BYTES" ] || complain "$crate is $bytes bytes, over $MAX_CRATE_BYTES"
else
    complain "$crate was not produced"
fi

exit "$fail"
