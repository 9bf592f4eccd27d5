# SPDX-License-Identifier: BSD-3-Clause
"""Compares the example consumer's lines with `quartic-report params`' JSON, bit for bit.

    compare_params.py PARAMS.json CONSUMER.txt

The JSON has 17 significant digits and the consumer the shortest round-trip text, so
both read back to the doubles they were printed from; they are compared by float.hex
(which tells 0.0 from -0.0) and null stands for a non-finite value. Exit 1 naming each
difference."""
import json
import sys


def bits(value):
    return None if value is None else float(value).hex()


def main(params_path, consumer_path):
    params = json.load(open(params_path))
    lines = [line.split() for line in open(consumer_path)]
    problems = []
    fields = [line for line in lines if line[0] not in ("regime", "harmonic")]
    regime = [line[1] for line in lines if line[0] == "regime"]
    if regime != [params["regime"]]:
        problems.append(f"regime: {regime} vs {params['regime']}")
    numbers = [k for k in params if k not in ("archetype", "class", "regime", "harmonics")]
    if [name for name, _ in fields] != numbers:
        problems.append(f"fields: {[name for name, _ in fields]} vs {numbers}")
    for name, text in fields:
        mine = None if text == "null" else float(text)
        if bits(mine) != bits(params.get(name)):
            problems.append(f"{name}: {text} vs {params.get(name)}")
    harmonics = [(int(n), kind, bits(float(c))) for _, n, kind, c in
                 (line for line in lines if line[0] == "harmonic")]
    expected = [(h["n"], h["kind"], bits(h["coefficient"])) for h in params["harmonics"]]
    if not expected or harmonics != expected:
        problems.append(f"harmonics: {len(harmonics)} terms vs {len(expected)} of params")
    for p in problems:
        print(f"{consumer_path}: {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
