"""The type stub names exactly what the module has: every public function, class and member."""

import ast
import pathlib

import osvp
import osvp._core as core

STUB = pathlib.Path(__file__).parents[1] / "osvp" / "_core.pyi"


def stub_names(body):
    names = set()
    for node in body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    return names


def test_stub_matches_the_module():
    tree = ast.parse(STUB.read_text())
    public = {n for n in dir(core) if not n.startswith("_")} | {"__version__"}
    assert stub_names(tree.body) == public
    assert set(osvp.__all__) == public
    for node in tree.body:
        if isinstance(node, ast.ClassDef) and node.name != "CheckFailure":
            real = {n for n in dir(getattr(core, node.name)) if not n.startswith("_")}
            assert stub_names(node.body) - {"__init__", "__eq__"} == real, node.name
            assert getattr(core, node.name).__doc__, node.name


def test_every_function_has_a_docstring():
    for name in osvp.__all__:
        value = getattr(osvp, name)
        if callable(value):
            assert value.__doc__ and len(value.__doc__) > 20, name
