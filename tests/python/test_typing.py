"""haif's types: the hand-written stubs of the compiled module (_haif.pyi) name exactly what the
built module has, with the same parameters and defaults; and the examples pass mypy against them
(Debian's python3-mypy, which tools/setup.sh installs), while a wrong call is caught."""
import ast
import importlib.util
import inspect
import os
import subprocess
import sys
import unittest

import haif
import support

PACKAGE = os.path.join(support.SOURCE_DIR, "tools", "python")
STUB = os.path.join(PACKAGE, "package", "haif", "_haif.pyi")


def signature_of_stub(node):
    """(parameter names, defaults by name) of a def in the stub, without self."""
    args = node.args
    names = [a.arg for a in args.posonlyargs + args.args + args.kwonlyargs]
    positional = args.posonlyargs + args.args
    defaults = {a.arg: ast.literal_eval(d) for a, d in zip(positional[len(positional) - len(args.defaults):], args.defaults)}
    defaults.update({a.arg: ast.literal_eval(d) for a, d in zip(args.kwonlyargs, args.kw_defaults) if d is not None})
    return [n for n in names if n != "self"], defaults


def signature_of_runtime(function):
    """The same from pybind11's docstring, whose first line is the signature."""
    first = (function.__doc__ or "").strip().splitlines()[0]
    tree = ast.parse("def " + first.split("(", 1)[0].strip() + "(" + first.split("(", 1)[1] + ": ...")
    return signature_of_stub(tree.body[0])


def stub_tree():
    with open(STUB) as file:
        tree = ast.parse(file.read())
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    variables = {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)}
    return functions, classes, variables


def is_property(node):
    return any(isinstance(d, ast.Name) and d.id == "property" for d in node.decorator_list)


class StubsMatchTheModule(unittest.TestCase):
    def test_module_names(self):
        functions, classes, variables = stub_tree()
        runtime = {name for name in vars(haif._haif) if not name.startswith("__")} | {"__version__"}
        aliases = {name for name in variables if name.startswith("_") and name != "__version__"}
        stub_names = set(functions) | set(classes) | (variables - aliases)
        self.assertEqual(stub_names, runtime)

    def test_functions(self):
        functions, _, _ = stub_tree()
        for name, node in functions.items():
            self.assertEqual(signature_of_stub(node), signature_of_runtime(getattr(haif._haif, name)), name)

    def test_classes(self):
        _, classes, _ = stub_tree()
        for class_name in ("RoomMazeEnv", "VectorEnv"):
            cls = getattr(haif._haif, class_name)
            members = {n.name: n for n in classes[class_name].body if isinstance(n, ast.FunctionDef)}
            runtime = {name for name in vars(cls) if not name.startswith("_")} | {"__init__"}
            self.assertEqual(set(members), runtime, class_name)
            for name, node in members.items():
                member = vars(cls)[name]
                if is_property(node):
                    self.assertIsInstance(member, property, f"{class_name}.{name}")
                else:
                    self.assertEqual(signature_of_stub(node), signature_of_runtime(member), f"{class_name}.{name}")

    def test_python_classes_keep_the_compiled_keywords(self):
        # haif.RoomMazeEnv / VectorEnv forward their keywords to the compiled classes.
        _, classes, _ = stub_tree()
        for class_name in ("RoomMazeEnv", "VectorEnv"):
            init = next(n for n in classes[class_name].body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
            names, defaults = signature_of_stub(init)
            python = inspect.signature(getattr(haif, class_name).__init__).parameters
            self.assertEqual([n for n in python if n not in ("self", "render_mode")], names, class_name)
            self.assertEqual({n: p.default for n, p in python.items() if n in defaults}, defaults, class_name)

    def test_package_ships_the_types(self):
        directory = os.path.dirname(haif.__file__)
        for name in ("py.typed", "_haif.pyi"):
            self.assertTrue(os.path.isfile(os.path.join(directory, name)), name)


class ExamplesPassMypy(unittest.TestCase):
    def mypy(self, *paths):
        if importlib.util.find_spec("mypy") is None:
            support.skip_or_fail(self, f"mypy is not installed for {sys.executable} (apt-get install python3-mypy)")
        cache = os.path.join(os.environ.get("HAIF_TEST_SCRATCH") or support.scratch_dir("mypy"), "mypy_cache")
        return subprocess.run([sys.executable, "-m", "mypy", "--config-file", os.path.join(PACKAGE, "mypy.ini"),
                               "--cache-dir", cache, "--no-error-summary", *paths], capture_output=True, text=True)

    def test_examples_have_no_type_errors(self):
        result = self.mypy(os.path.join(PACKAGE, "examples"), os.path.join(PACKAGE, "bench.py"))
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)

    def test_a_wrong_call_is_an_error(self):
        wrong = os.path.join(support.scratch_dir("mypy-wrong"), "wrong.py")
        with open(wrong, "w") as file:
            file.write("import haif\nenv = haif.RoomMazeEnv(rows='two')\nvector = haif.VectorEnv(4)\n"
                       "vector.num_envs = 3\nprint(haif.__version__ + 1)\n")
        result = self.mypy(wrong)
        self.assertNotEqual(result.returncode, 0)
        for line in (2, 4, 5):
            self.assertIn(f"wrong.py:{line}: error", result.stdout)


if __name__ == "__main__":
    unittest.main()
