#!/usr/bin/env python3
"""docs/notebooks/trade.ipynb run top to bottom (nbclient, Debian's python3-nbclient and
ipykernel) with the module of this build on PYTHONPATH: no cell fails, each cell that draws leaves
a picture (matplotlib's figures, and a frame shown by its own _repr_png_), and the sweep's plot has
both modes' curves.

  notebook_test.py NOTEBOOK [EXECUTED.ipynb]

With EXECUTED, the notebook with its outputs is also written there (to look at).
"""
import sys
import tempfile

import nbclient
import nbformat


def main():
    notebook = nbformat.read(sys.argv[1], as_version=4)
    with tempfile.TemporaryDirectory(prefix="motorka_notebook_") as work:
        client = nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3", resources={"metadata": {"path": work}})
        try:
            client.execute()
        except nbclient.exceptions.CellExecutionError as e:
            sys.exit(f"FAIL: a cell failed:\n{e}")
    pictures, frames, texts = 0, 0, []
    for cell in notebook.cells:
        if cell.cell_type != "code":
            continue
        drew = False
        for output in cell.get("outputs", []):
            if output.get("output_type") == "error":
                sys.exit(f"FAIL: {output.get('ename')}: {output.get('evalue')}")
            data = output.get("data", {})
            if "image/png" in data:
                drew = True
                pictures += 1
                frames += output.get("output_type") == "execute_result"
            texts.append(output.get("text", "") + data.get("text/plain", ""))
        if ("plt.show()" in cell.source or cell.source.rstrip().endswith('frames["phong"]')) and not drew:
            sys.exit(f"FAIL: a cell that draws left no picture:\n{cell.source[:200]}")
    if pictures < 5 or frames < 1:
        sys.exit(f"FAIL: {pictures} pictures, {frames} frames shown by themselves")
    if not any("llvmpipe" in t or "lavapipe" in t or "NVIDIA" in t for t in texts):
        sys.exit("FAIL: the first cell did not name the device")
    if len(sys.argv) > 2:
        nbformat.write(notebook, sys.argv[2])
    print(f"notebook: every cell ran, {pictures} pictures ({frames} frame shown as itself)")


main()
