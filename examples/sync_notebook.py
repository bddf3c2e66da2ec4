"""Write sitfly_tour.ipynb from sitfly_tour.py, its plain-script twin: the script's
`# %%` cells become code cells, `# %% [markdown]` cells markdown cells (comment marks
removed). tests/python/test_examples.py checks that the committed notebook is this
script's, so edit the .py and run:

    /usr/bin/python3 examples/sync_notebook.py
"""

import pathlib
import sys

import nbformat

HERE = pathlib.Path(__file__).resolve().parent


def cells(script_text):
    """[(kind, source)] of a `# %%` script, kind 'code' or 'markdown'."""
    out = []
    for chunk in script_text.split("# %%")[1:]:
        head, _, body = chunk.partition("\n")
        body = body.strip("\n")
        if head.strip() == "[markdown]":
            lines = [line[2:] if line.startswith("# ") else line.lstrip("#") for line in body.splitlines()]
            out.append(("markdown", "\n".join(lines)))
        else:
            out.append(("code", body))
    return out


def notebook(script_text):
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3 (ipykernel)",
                                 "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    for k, (kind, source) in enumerate(cells(script_text)):
        cell = (nbformat.v4.new_markdown_cell if kind == "markdown" else nbformat.v4.new_code_cell)(source)
        cell["id"] = f"cell-{k}"
        nb.cells.append(cell)
    return nbformat.writes(nb) + "\n"


def main():
    script = HERE / "sitfly_tour.py"
    target = HERE / "sitfly_tour.ipynb"
    target.write_text(notebook(script.read_text()))
    print(f"wrote {target}", file=sys.stderr)


if __name__ == "__main__":
    main()
