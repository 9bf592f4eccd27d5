# SPDX-License-Identifier: BSD-3-Clause
"""The paper's notebook as a peer (a benchmark, not a test): runs the code cells of
taxonomy_supporting_info.ipynb (the public repository teepanis/universal-spectral-structure,
read at run time and never kept here) headless, in one namespace, and saves every figure
a cell leaves open as PNG at 150 dpi and PDF, as `quartic-report run --format png,pdf`
writes the paper's figures.

    /usr/bin/python3 bench/peers/notebook.py NOTEBOOK.ipynb OUTPUT_DIR

bench/peers/README.md says how it is timed against `quartic-report run`."""
import json
import os
import sys

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)


def code_cells(path):
    with open(path, encoding="utf-8") as f:
        notebook = json.load(f)
    for cell in notebook["cells"]:
        if cell.get("cell_type") == "code":
            yield "".join(cell["source"])


def main(notebook, out):
    os.makedirs(out, exist_ok=True)
    namespace = {"__name__": "__main__"}
    saved = 0
    for i, source in enumerate(code_cells(notebook)):
        exec(compile(source, f"{notebook}:cell{i}", "exec"), namespace)
        for number in plt.get_fignums():
            figure = plt.figure(number)
            base = os.path.join(out, f"cell{i}-figure{number}")
            figure.savefig(base + ".png", dpi=150)
            figure.savefig(base + ".pdf")
            saved += 1
        plt.close("all")
    return 0 if saved else 1  # a run that drew nothing measured nothing


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
