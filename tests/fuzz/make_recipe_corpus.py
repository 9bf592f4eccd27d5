#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the seed corpus of the recipe fuzzer (tests/fuzz/corpus/recipe/).

    make_recipe_corpus.py QUARTIC_REPORT_BIN OUT_DIR

A figure of 30 x 30 pixels (kind archetypes) gives one PNG and one JSON written by `run`;
the other seeds are those two taken apart as a hostile file would be: cut short, a chunk
claiming 2^31 - 1 bytes, a bad CRC, two experiments, a SHA-256 that does not match, none,
terminal escapes, a compressed experiment, data after IEND, no image data, a small
deflate bomb; JSON with two members, the wrong types, escapes, deep nesting, bad syntax."""

import hashlib
import json
import os
import struct
import subprocess
import sys
import tempfile
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"
KEY_TEXT = b"quartic-report experiment"
KEY_SHA = b"quartic-report experiment SHA-256"


def chunks_of(png):
    out, at = [], 8
    while at + 12 <= len(png):
        (n,) = struct.unpack(">I", png[at:at + 4])
        out.append((png[at + 4:at + 8], png[at + 8:at + 8 + n]))
        at += 12 + n
    return out


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png_of(chunks):
    return SIGNATURE + b"".join(chunk(k, d) for k, d in chunks)


def itxt(key, text):
    return (b"iTXt", key + b"\0\0\0\0\0" + text)


def ours(kind, data):
    return kind == b"iTXt" and (data.startswith(KEY_TEXT + b"\0") or data.startswith(KEY_SHA + b"\0"))


def carrying(png, carried):
    """The PNG with its experiment chunks replaced by `carried`, after IHDR."""
    out = []
    for kind, data in chunks_of(png):
        if ours(kind, data):
            continue
        out.append((kind, data))
        if kind == b"IHDR":
            out.extend(carried)
    return png_of(out)


def sha(text):
    return hashlib.sha256(text).hexdigest().encode()


def png_seeds(png, text):
    ihdr = chunks_of(png)[0]
    claim = SIGNATURE + chunk(*ihdr) + struct.pack(">I", 0x7FFFFFFF) + b"iTXt" + KEY_TEXT
    escape = b"kind: archetypes\ntitle: \"\x1b]0;owned\x07\x1b[2J\"\n"
    c1 = b"kind: archetypes\n# \xc2\x9b2J\n"
    alias = b"kind: archetypes\ntitle: &t x\ncaption: *t\n"
    row = b"\0" * (1 + 3 * 4096)
    z = zlib.compressobj(9)
    bomb = b"".join(z.compress(row) for _ in range(2048)) + z.flush()
    bomb_ihdr = (b"IHDR", struct.pack(">IIBBBBB", 4096, 2048, 8, 2, 0, 0, 0))
    bad_crc = bytearray(png)
    bad_crc[18] ^= 1
    return {
        "png-valid.png": png,
        "png-cut.png": png[: len(png) // 2],
        "png-signature-only.png": SIGNATURE,
        "png-claim-2GiB.png": claim.ljust(141, b"x"),
        "png-bad-crc.png": bytes(bad_crc),
        "png-trailing.png": png + b"x",
        "png-no-idat.png": png_of([c for c in chunks_of(png) if c[0] != b"IDAT"]),
        "png-two-experiments.png": carrying(png, [itxt(KEY_SHA, sha(text)), itxt(KEY_TEXT, text),
                                                  itxt(KEY_TEXT, b"kind: wick\n")]),
        "png-edited.png": carrying(png, [itxt(KEY_SHA, sha(text)), itxt(KEY_TEXT, text + b"#\n")]),
        "png-no-sha.png": carrying(png, [itxt(KEY_TEXT, text)]),
        "png-escape.png": carrying(png, [itxt(KEY_SHA, sha(escape)), itxt(KEY_TEXT, escape)]),
        "png-c1.png": carrying(png, [itxt(KEY_SHA, sha(c1)), itxt(KEY_TEXT, c1)]),
        "png-alias.png": carrying(png, [itxt(KEY_SHA, sha(alias)), itxt(KEY_TEXT, alias)]),
        "png-ztxt.png": carrying(png, [(b"zTXt", KEY_TEXT + b"\0\0" + zlib.compress(text))]),
        "png-bomb.png": png_of([bomb_ihdr, itxt(KEY_SHA, sha(text)), itxt(KEY_TEXT, text),
                                (b"IDAT", bomb), (b"IEND", b"")]),
    }


def json_seeds(doc, text):
    t = text.decode()
    good = {"sha256": sha(text).decode(), "experiment": t}
    escape = "kind: archetypes\ntitle: \"\x1b[2J\"\n"

    def provenance(body):
        return ('{"name": "x", "provenance": {' + body + "}}\n").encode()

    pair = '"sha256": %s, "experiment": %s' % (json.dumps(good["sha256"]), json.dumps(t))
    return {
        "json-valid.json": doc,
        "json-small.json": json.dumps({"provenance": good}).encode(),
        "json-two-experiments.json": provenance(pair + ', "experiment": "kind: wick\\n"'),
        "json-two-provenances.json": ('{"provenance": {%s}, "provenance": {}}' % pair).encode(),
        "json-edited.json": json.dumps({"provenance": dict(good, experiment=t + "#\n")}).encode(),
        "json-escape.json": json.dumps({"provenance": {"sha256": sha(escape.encode()).decode(),
                                                       "experiment": escape}}).encode(),
        "json-experiment-number.json": provenance('"sha256": "0", "experiment": 5'),
        "json-provenance-list.json": b'{"provenance": [{"experiment": "kind: wick\\n"}]}',
        "json-no-provenance.json": b'{"name": "x"}\n',
        "json-deep.json": b"{\"data\": " + b"[" * 2000 + b"]" * 2000 + b"}",
        "json-broken.json": b'{"provenance": {"experiment": "kind: wick\\n"',
        "json-bad-utf8.json": b'{"provenance": {"experiment": "\xff"}}',
    }


def main():
    binary, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        yaml = os.path.join(tmp, "tiny.yaml")
        with open(yaml, "w") as f:
            f.write("kind: archetypes\nsize: [1, 1]\ndpi: 30\n")
        subprocess.run([binary, "run", yaml, "-o", tmp, "--format", "png", "--quiet"], check=True)
        with open(os.path.join(tmp, "tiny.png"), "rb") as f:
            png = f.read()
        with open(os.path.join(tmp, "tiny.json"), "rb") as f:
            doc = f.read()
        with open(yaml, "rb") as f:
            text = f.read()
    seeds = {**png_seeds(png, text), **json_seeds(doc, text), "empty": b""}
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
