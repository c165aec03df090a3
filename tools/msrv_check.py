#!/usr/bin/env python3
"""Helpers for tools/msrv_check.sh (stdlib only).

  library-manifest CARGO_TOML  print a manifest with only the library's dependencies
  report RUST_VERSION          read `cargo metadata` on stdin, check every package against it
"""
import json
import sys
import tomllib

# The first release of each edition: a crate that declares no rust-version needs at least this.
EDITION_MINIMUM = {"2015": "1.0", "2018": "1.31", "2021": "1.56", "2024": "1.85"}
# Minimums that a dependency states in its documentation but not in its manifest (the edition
# bound alone would under-report them). Name: (Rust version, where it is stated).
DOCUMENTED_MINIMUM = {"defmt": ("1.76", "defmt's README, section MSRV")}


def version_key(text):
    return tuple(int(part) for part in text.split("."))


def toml_value(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{json.dumps(k)} = {toml_value(v)}" for k, v in value.items()) + " }"
    raise SystemExit(f"msrv_check: cannot write {value!r} back as TOML")


def table(name, entries):
    lines = [f"[{name}]"] + [f"{json.dumps(k)} = {toml_value(v)}" for k, v in entries.items()]
    return "\n".join(lines) + "\n"


def library_manifest(path):
    """The package's name, version, edition, rust-version, features and normal dependencies:
    what a dependent resolves. Dev-dependencies (host tools, newer Rust) are left out."""
    with open(path, "rb") as f:
        manifest = tomllib.load(f)
    package = manifest["package"]
    keep = {k: package[k] for k in ("name", "version", "edition", "rust-version") if k in package}
    out = [table("package", keep), table("features", manifest.get("features", {}))]
    out.append(table("dependencies", manifest.get("dependencies", {})))
    for target, sections in manifest.get("target", {}).items():
        if "dependencies" in sections:
            out.append(table(f"target.{json.dumps(target)}.dependencies", sections["dependencies"]))
    print("\n".join(out))


def report(ours):
    metadata = json.load(sys.stdin)
    root = metadata["resolve"]["root"]
    worst, failures = ("0.0", None), []
    for package in sorted(metadata["packages"], key=lambda p: p["name"]):
        if package["id"] == root:
            continue
        needs = package.get("rust_version")
        source = "rust-version"
        if not needs and package["name"] in DOCUMENTED_MINIMUM:
            needs, source = DOCUMENTED_MINIMUM[package["name"]]
        elif not needs:
            needs, source = EDITION_MINIMUM[package["edition"]], f"edition {package['edition']}"
        print(f"  {package['name']} {package['version']}: Rust {needs} ({source})")
        if version_key(needs) > version_key(worst[0]):
            worst = (needs, f"{package['name']} {package['version']}")
        if version_key(needs) > version_key(ours):
            failures.append(f"{package['name']} {package['version']} needs Rust {needs}")
    print(f"msrv_check: the library's dependencies need Rust {worst[0]} ({worst[1]}); declared {ours}")
    if failures:
        sys.exit("msrv_check: above the declared rust-version: " + "; ".join(failures)
                 + " (raise rust-version in Cargo.toml and the README, or lower the dependency)")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "library-manifest":
        library_manifest(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "report":
        report(sys.argv[2])
    else:
        sys.exit(__doc__)
