#!/usr/bin/env python3
"""Every reference to a document's section resolves: where the code, the scripts or the
documents cite `docs/NAME.md, *Section*` (or `"Section"`, or a markdown link
`[NAME.md](NAME.md), *Section*`), NAME.md has a heading with that
text. Comments point at sections instead of carrying figures, so a renamed section would
otherwise leave them pointing nowhere. A citation may wrap across comment lines.

    check_doc_references.py SOURCE_DIR

Prints each dangling reference (file, the cited document and section) and exits 1 if any.
"""
import os
import re
import sys

SEARCHED = ("host", "kernels", "app", "viewer", "bench", "tests", "ci", "cmake", "fuzz",
            "docs", "README.md", "CHANGELOG.md", "CMakeLists.txt")
SUFFIXES = (".cpp", ".h", ".cl", ".sh", ".py", ".cmake", ".txt", ".md")
# a line break and the comment markers after it count as one space
WRAP = re.compile(r"\s*\n\s*(?://+|#+|\*(?!\S*\*)|)\s*")
CITATION = re.compile(r"(?:docs/)?\b([a-z][a-z_-]*\.md)\)?,? (?:\*([^*/\s][^*\n]{0,80})\*|\"([^\"\n]{1,80})\")")
HEADING = re.compile(r"^#+ (.+?)\s*$", re.M)


def files(root):
    for top in SEARCHED:
        path = os.path.join(root, top)
        if os.path.isfile(path):
            yield path
        for folder, _, names in os.walk(path):
            for name in names:
                if name.endswith(SUFFIXES):
                    yield os.path.join(folder, name)


def headings(root, document, cache):
    if document not in cache:
        path = os.path.join(root, "docs", document)
        if document in ("README.md", "CHANGELOG.md"):
            path = os.path.join(root, document)
        try:
            with open(path) as f:
                cache[document] = set(HEADING.findall(f.read()))
        except FileNotFoundError:
            cache[document] = None
    return cache[document]


def main(root):
    cache, dangling, checked = {}, 0, 0
    for path in files(root):
        with open(path, errors="replace") as f:
            text = WRAP.sub(" ", f.read())
        for m in CITATION.finditer(text):
            document, section = m.group(1), m.group(2) or m.group(3)
            known = headings(root, document, cache)
            if known is None and not os.path.exists(os.path.join(root, "docs", document)):
                continue  # a file of another project (ci/oclgrind/README.md and the like)
            checked += 1
            if section not in known:
                print(f"{os.path.relpath(path, root)}: cites {document}, *{section}*, "
                      f"which has no such heading")
                dangling += 1
    if dangling:
        print(f"check_doc_references: {dangling} of {checked} references dangle", file=sys.stderr)
        return 1
    print(f"check_doc_references: {checked} references to documents' sections resolve")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
