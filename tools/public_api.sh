#!/usr/bin/env bash
# The public API, listed from rustdoc, against the committed api/public-api.txt.
#
#   tools/public_api.sh             fail (and show the difference) if the API changed
#   tools/public_api.sh --bless     rewrite api/public-api.txt after an intended change
#   tools/public_api.sh --base REV  also fail if api/public-api.txt differs from git REV while
#                                   CHANGELOG.md does not (CI passes its target branch, if any)
#
# Documented with every feature, as docs.rs shows it (`all-features`): each one is additive.
# `default` is the empty set, so naming it or not changes nothing.
set -euo pipefail
cd "$(dirname "$0")/.."

listing=api/public-api.txt
bless=0
base=
case "${1-}" in
    --bless) bless=1 ;;
    --base) base=${2:?--base needs a git revision} ;;
    "") ;;
    *) echo "usage: tools/public_api.sh [--bless | --base REV]" >&2; exit 2 ;;
esac

# The features to document ("none" for none), then where cargo puts the docs.
read -r features target_dir < <(cargo metadata --no-deps --format-version 1 | python3 -c '
import json, sys
metadata = json.load(sys.stdin)
package = next(p for p in metadata["packages"] if p["name"] == "attitude")
features = ",".join(f for f in sorted(package["features"]) if f != "default")
print(features or "none", metadata["target_directory"])')
if [ "$features" = none ]; then features=; fi
doc_dir="$target_dir/doc/attitude"

# rustdoc never deletes the page of a removed item, so start from an empty crate directory.
rm -rf "$doc_dir"
cargo doc -p attitude --no-deps --quiet --features "$features"
current=$(python3 tools/public_api.py "$doc_dir")

if [ "$bless" = 1 ]; then
    mkdir -p "$(dirname "$listing")"
    printf '%s\n' "$current" >"$listing"
    echo "public_api: wrote $listing ($(wc -l <"$listing") lines); say what changed in CHANGELOG.md"
    exit 0
fi

if ! diff -u "$listing" <(printf '%s\n' "$current"); then
    echo "public_api: the public API changed: update api/public-api.txt (tools/public_api.sh --bless)" \
        "and CHANGELOG.md" >&2
    exit 1
fi
echo "public_api: the code matches $listing ($(wc -l <"$listing") lines)"

if [ -n "$base" ] && ! git diff --quiet "$base" -- "$listing" && git diff --quiet "$base" -- CHANGELOG.md; then
    echo "public_api: $listing changed since $base but CHANGELOG.md did not: say what changed" \
        "(and, if it breaks, how to migrate) in CHANGELOG.md" >&2
    exit 1
fi
