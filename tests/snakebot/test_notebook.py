"""The example notebook runs from top to bottom (examples/api.ipynb)."""

from __future__ import annotations

import nbformat
from nbclient import NotebookClient

from tests.conftest import ROOT


def test_the_example_notebook_runs_without_an_error():
    notebook = nbformat.read(ROOT / "examples/api.ipynb", as_version=4)
    NotebookClient(notebook, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(ROOT)}}).execute()
    outputs = [output for cell in notebook.cells if cell.cell_type == "code"
               for output in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    printed = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert "flat: ok" in printed and "generations, best by generation" in printed
    assert "control period 0.04 s" in printed
