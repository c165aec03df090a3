#!/usr/bin/env python3
"""Print the crate's public API from `cargo doc`'s HTML (target/doc/attitude), one line per fact.

Stable rustdoc has no JSON output, but its HTML holds every public item page with the item's
declaration (`item-decl`) and one `code-header` per method, impl and trait item. This reads
those, drops the markup (so doc links and the toolchain's doc URLs don't matter), and sorts the
lines of each page (so moving a method within a file is not an API change). Auto-trait and
blanket impls are skipped: they follow from the rest and change with the compiler.
"""
import html
import os
import re
import sys

TAG = re.compile(r"<[^>]+>")
SPACE = re.compile(r"\s+")
DECL = re.compile(r'<pre class="rust item-decl"><code>(.*?)</code></pre>', re.S)
HEADER = re.compile(r'<h[34] class="code-header">(.*?)</h[34]>', re.S)
MODULE_ITEM = re.compile(r'<dt[^>]*>(?:<code>(pub use .*?)</code>|<a class="(\w+)"[^>]*>(.*?)</a>)', re.S)
# Everything after these headings is derived (auto traits, blanket impls) rather than written.
DERIVED = ('id="synthetic-implementations"', 'id="blanket-implementations"')


WHERE = re.compile(r'<(?:div|span) class="where')
# rustdoc wraps long signatures over lines; the listing wants one spelling per signature.
WRAPPED = ((re.compile(r"\( "), "("), (re.compile(r",? \)"), ")"), (re.compile(r",? \}"), " }"))


def text(fragment):
    plain = TAG.sub("", WHERE.sub(" <", fragment.replace("<wbr>", "")))
    plain = SPACE.sub(" ", html.unescape(plain)).strip()
    for pattern, replacement in WRAPPED:
        plain = pattern.sub(replacement, plain)
    return plain


def written_part(page):
    cut = min((page.find(marker) for marker in DERIVED if marker in page), default=len(page))
    return page[:cut]


def trait_impl_lines(section):
    """A trait impl's methods are the trait's; its header and associated types/consts are ours."""
    lines = {text(m) for m in HEADER.findall(section)}
    return {line for line in lines if not re.match(r"(?:unsafe )?fn ", line)}


def item_name(rel_path):
    parts = rel_path[: -len(".html")].split("/")
    if parts[-1] == "index":
        return "mod " + "::".join(["attitude"] + parts[:-1])
    kind, _, name = parts[-1].partition(".")
    return f"{kind} " + "::".join(["attitude"] + parts[:-1] + [name])


def page_lines(page, is_module):
    if is_module:
        lines = set()
        for reexport, kind, name in MODULE_ITEM.findall(page):
            lines.add(text(reexport) if reexport else f"{kind} {text(name)}")
        return sorted(lines)
    page = written_part(page)
    own, _, trait_impls = page.partition('id="trait-implementations"')
    lines = {text(m) for m in DECL.findall(own)} | {text(m) for m in HEADER.findall(own)}
    lines |= trait_impl_lines(trait_impls)
    return sorted(line for line in lines if line)


def main(doc_dir):
    out = []
    for root, _, files in os.walk(doc_dir):
        for file in files:
            path = os.path.join(root, file)
            rel = os.path.relpath(path, doc_dir).replace(os.sep, "/")
            if not file.endswith(".html") or rel == "all.html":
                continue
            with open(path, encoding="utf-8") as f:
                page = f.read()
            # Pages for private modules' items are redirects to the public path.
            if 'http-equiv="refresh"' in page:
                continue
            out.append((item_name(rel), page_lines(page, file == "index.html")))
    if not out:
        sys.exit(f"public_api: no rustdoc pages under {doc_dir}")
    for name, lines in sorted(out):
        print(name)
        for line in lines:
            print("    " + line)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "target/doc/attitude")
