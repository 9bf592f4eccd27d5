#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The links and ids of an HTML page, read as a browser resolves them (urllib.parse).

    html_links.py PAGE.html

Prints one line per URL of a src or href attribute: "file PATH" for a URL that resolves,
against the page's file:// address, to a file URL (PATH unquoted), "id ID" for a link to
a fragment of the page, and "other URL" for anything else (another scheme: a script, a
site). Then "duplicate ID" for each id given more than once and "missing ID" for each
fragment linked to that no element has."""

import pathlib
import sys
from collections import Counter
from html.parser import HTMLParser
from urllib.parse import unquote, urljoin, urlparse


class Collect(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.urls, self.ids = [], []

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("href", "src"):
                self.urls.append(value)
            elif name == "id":
                self.ids.append(value)


def main():
    page = pathlib.Path(sys.argv[1]).resolve()
    parser = Collect()
    parser.feed(page.read_text(encoding="utf-8"))
    base = page.as_uri()
    ids = Counter(parser.ids)
    for url in parser.urls:
        resolved = urlparse(urljoin(base, url))
        if url.startswith("#"):
            fragment = unquote(resolved.fragment)
            print("id", fragment)
            if fragment not in ids:
                print("missing", fragment)
        elif resolved.scheme == "file" and not resolved.query and not resolved.fragment:
            print("file", unquote(resolved.path))
        else:
            print("other", url)
    for name, n in ids.items():
        if n > 1:
            print("duplicate", name)


if __name__ == "__main__":
    main()
