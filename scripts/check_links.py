#!/usr/bin/python3
"""Checks every relative link of the repository's Markdown files (README.md,
docs/, validation/, scenes/, python/): the file it names exists, and the
anchor (#...) names a heading of it (GitHub's slugs). CI runs it (ctest
docs_links); it prints each broken link with its file and line.

    /usr/bin/python3 scripts/check_links.py
"""
import glob
import os
import re
import sys

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)|!\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^\s*```")


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to '-'."""
    h = heading.strip().lower()
    h = re.sub(r"[`*~]", "", h)
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")


def anchors(path, cache={}):
    if path not in cache:
        out, fenced = set(), False
        counts = {}
        for line in open(path, encoding="utf-8"):
            if FENCE.match(line):
                fenced = not fenced
            if fenced:
                continue
            m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
            if m:
                s = slug(m.group(1))
                n = counts.get(s, 0)
                counts[s] = n + 1
                out.add(s if n == 0 else f"{s}-{n}")
        cache[path] = out
    return cache[path]


files = [os.path.join(root, "README.md")]
for d in ("docs", "validation", "scenes", "python"):
    files += glob.glob(os.path.join(root, d, "**", "*.md"), recursive=True)
bad = 0
checked = 0
for md in sorted(files):
    fenced = False
    for n, line in enumerate(open(md, encoding="utf-8"), 1):
        if FENCE.match(line):
            fenced = not fenced
        if fenced:
            continue
        line = re.sub(r"`[^`]*`", "", line)  # code spans are not links
        for m in LINK.finditer(line):
            target = m.group(1) or m.group(2)
            if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
                continue
            checked += 1
            path, _, anchor = target.partition("#")
            dest = md if not path else os.path.normpath(os.path.join(os.path.dirname(md), path))
            why = None
            if not os.path.exists(dest):
                why = "no such file"
            elif anchor and dest.endswith(".md") and anchor not in anchors(dest):
                why = f"no heading '#{anchor}' in {os.path.relpath(dest, root)}"
            if why:
                bad += 1
                print(f"{os.path.relpath(md, root)}:{n}: ({target}): {why}")
print(f"check_links: {checked} relative links, {bad} broken")
sys.exit(1 if bad else 0)
