"""The type stubs of the extension (flexarm/_flexarm.pyi) against the built module.

Editors complete names and show signatures from the stubs, so they must say what the bindings
do: every name flexarm re-exports from _flexarm has a stub; every stubbed function's parameters
(names, order, keyword-only markers, defaults) are those pybind11 reports in ``__doc__``; every
runtime method and property of a class is declared, and nothing is declared that the module
lacks. The stubs are only parsed (``ast``) and their annotations evaluated; nothing is run.
"""

import __future__

import ast
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import pytest

import flexarm
from flexarm import _flexarm

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_PACKAGE = os.path.join(HERE, os.pardir, "flexarm")


def _stub_path() -> str:
    """The stub of the source tree (what is edited), else the one beside the imported package."""
    for folder in (SOURCE_PACKAGE, os.path.dirname(flexarm.__file__)):
        path = os.path.join(folder, "_flexarm.pyi")
        if os.path.isfile(path):
            return os.path.normpath(path)
    pytest.fail("flexarm/_flexarm.pyi not found beside the tests or the imported package")


# ---- Signatures --------------------------------------------------------------------------------

MISSING = object()  # no default
UNKNOWN = object()  # a default whose value is not a literal (or `...` in a stub)


@dataclass(frozen=True)
class Param:
    name: str
    kind: str  # "positional_only", "positional", "keyword_only", "var_positional", "var_keyword"
    default: object = MISSING

    def describe(self) -> str:
        marks = {"keyword_only": "*, ", "positional_only": "/", "var_positional": "*",
                 "var_keyword": "**"}
        text = marks.get(self.kind, "") + self.name
        if self.default is not MISSING:
            text += "=" + ("?" if self.default is UNKNOWN else repr(self.default))
        return text


def describe(params: List[Param]) -> str:
    return "(" + ", ".join(param.describe() for param in params) + ")"


def _unquoted(text: str, start: int = 0):
    """(index, character, bracket depth after it) for each character of `text` from `start` that
    is outside quoted text."""
    depth, quote, k = 0, None, start
    while k < len(text):
        c = text[k]
        if quote:
            if c == "\\":
                k += 1
            elif c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        else:
            depth += 1 if c in "([{" else -1 if c in ")]}" else 0
            yield k, c, depth
        k += 1


def _closing(text: str, start: int) -> int:
    """Index of the bracket closing the one at `start`, skipping quoted text."""
    for k, c, depth in _unquoted(text, start):
        if c in ")]}" and depth == 0:
            return k
    raise ValueError(f"unbalanced brackets in {text!r}")


def _split_top_level(text: str) -> List[str]:
    """`text` split at the commas outside brackets and quotes."""
    pieces, begin = [], 0
    for k, c, depth in _unquoted(text):
        if c == "," and depth == 0:
            pieces.append(text[begin:k])
            begin = k + 1
    pieces.append(text[begin:])
    return [piece.strip() for piece in pieces if piece.strip()]


def _literal(text: str) -> object:
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return UNKNOWN


def parse_pybind_signature(line: str, name: str) -> List[Param]:
    """The parameters of one pybind11 signature line ``name(a: T, *, b: U = 1) -> R``."""
    if not line.startswith(name + "("):
        raise ValueError(f"{name}: expected a signature line starting {name}(, got {line!r}")
    opening = len(name)
    inside = line[opening + 1:_closing(line, opening)]
    params: List[Param] = []
    kind = "positional"
    for piece in _split_top_level(inside):
        if piece == "*":
            kind = "keyword_only"
            continue
        if piece == "/":
            params = [Param(p.name, "positional_only", p.default) for p in params]
            continue
        declaration, equals, default = piece.partition(" = ")
        declared = declaration.split(":", 1)[0].strip()
        if declared.startswith("**"):
            params.append(Param(declared[2:], "var_keyword"))
        elif declared.startswith("*"):
            params.append(Param(declared[1:], "var_positional"))
            kind = "keyword_only"
        else:
            params.append(Param(declared, kind, _literal(default) if equals else MISSING))
    return params


def runtime_signatures(function, name: str, method: bool) -> List[List[Param]]:
    """The signature(s) pybind11 wrote into `function.__doc__`, `self` left out for a method.

    An overloaded function's doc is ``name(*args, **kwargs)`` then ``Overloaded function.`` and
    one numbered signature per overload; each is returned.
    """
    lines = (function.__doc__ or "").strip().splitlines()
    if not lines:
        raise ValueError(f"{name}: no __doc__ to read the signature from")
    if len(lines) > 1 and lines[1].strip() == "Overloaded function.":
        signatures = [parse_pybind_signature(line.strip().split(". ", 1)[1], name)
                      for line in lines[2:] if line.strip()[:1].isdigit() and
                      line.strip().split(". ", 1)[1].startswith(name + "(")]
    else:
        signatures = [parse_pybind_signature(lines[0].strip(), name)]
    if method:
        for params in signatures:
            if not params or params[0].name != "self":
                raise ValueError(f"{name}: expected `self` first in {describe(params)}")
        signatures = [params[1:] for params in signatures]
    return signatures


def stub_signature(node: ast.FunctionDef, method: bool) -> List[Param]:
    """The parameters of a stub `def`, `self` left out for a method (not a static one)."""
    arguments = node.args
    positional = arguments.posonlyargs + arguments.args
    defaults = [None] * (len(positional) - len(arguments.defaults)) + list(arguments.defaults)

    def default_of(expression: Optional[ast.expr]) -> object:
        if expression is None:
            return MISSING
        if isinstance(expression, ast.Constant) and expression.value is Ellipsis:
            return UNKNOWN
        return _literal(ast.unparse(expression))

    params = [Param(argument.arg,
                    "positional_only" if k < len(arguments.posonlyargs) else "positional",
                    default_of(default))
              for k, (argument, default) in enumerate(zip(positional, defaults))]
    if arguments.vararg:
        params.append(Param(arguments.vararg.arg, "var_positional"))
    params += [Param(argument.arg, "keyword_only", default_of(default))
               for argument, default in zip(arguments.kwonlyargs, arguments.kw_defaults)]
    if arguments.kwarg:
        params.append(Param(arguments.kwarg.arg, "var_keyword"))
    if method:
        if not params or params[0].name != "self":
            raise ValueError(f"{node.name}: a method stub without `self` first")
        params = params[1:]
    return params


def signature_mismatch(runtime: List[Param], stub: List[Param]) -> Optional[str]:
    """Why a stub's parameters are not the runtime ones, or None if they agree."""
    if [p.name for p in runtime] != [p.name for p in stub]:
        return "parameter names differ"
    for r, s in zip(runtime, stub):
        if r.kind != s.kind:
            return f"{r.name}: {s.kind} in the stub, {r.kind} in the bindings"
        if (r.default is MISSING) != (s.default is MISSING):
            return f"{r.name}: a default on one side only"
        if UNKNOWN not in (r.default, s.default) and r.default != s.default:
            return f"{r.name}: default {s.default!r} in the stub, {r.default!r} in the bindings"
    return None


# ---- The stub file, read with ast --------------------------------------------------------------

def _decorators(node: ast.FunctionDef) -> List[str]:
    return [ast.unparse(decorator) for decorator in node.decorator_list]


@dataclass
class StubClass:
    node: ast.ClassDef
    methods: Dict[str, List[ast.FunctionDef]] = field(default_factory=dict)
    properties: Dict[str, bool] = field(default_factory=dict)  # name -> writable
    static: set = field(default_factory=set)

    @property
    def bases(self) -> List[str]:
        return [ast.unparse(base) for base in self.node.bases]

    @property
    def members(self) -> set:
        return set(self.methods) | set(self.properties)


@dataclass
class Stub:
    tree: ast.Module
    functions: Dict[str, List[ast.FunctionDef]] = field(default_factory=dict)
    classes: Dict[str, StubClass] = field(default_factory=dict)
    variables: set = field(default_factory=set)  # annotated or assigned module names

    @property
    def names(self) -> set:
        return set(self.functions) | set(self.classes) | self.variables


def read_stub(source: str) -> Stub:
    tree = ast.parse(source)
    stub = Stub(tree)
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            stub.functions.setdefault(node.name, []).append(node)
        elif isinstance(node, ast.ClassDef):
            stub.classes[node.name] = read_class(node)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            stub.variables.add(node.target.id)
        elif isinstance(node, ast.Assign):
            stub.variables.update(t.id for t in node.targets if isinstance(t, ast.Name))
    return stub


def read_class(node: ast.ClassDef) -> StubClass:
    stub = StubClass(node)
    for item in node.body:
        if isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
            stub.properties[item.target.id] = True  # a plain attribute can be assigned
        elif isinstance(item, ast.FunctionDef):
            decorators = _decorators(item)
            if "property" in decorators:
                stub.properties.setdefault(item.name, False)
            elif f"{item.name}.setter" in decorators:
                stub.properties[item.name] = True
            else:
                stub.methods.setdefault(item.name, []).append(item)
                if "staticmethod" in decorators:
                    stub.static.add(item.name)
    return stub


@pytest.fixture(scope="module")
def stub_source() -> str:
    with open(_stub_path(), encoding="utf-8") as stream:
        return stream.read()


@pytest.fixture(scope="module")
def stub(stub_source) -> Stub:
    return read_stub(stub_source)


# ---- The runtime module ------------------------------------------------------------------------

# Members every class has, or that need no stub (object's own).
IGNORED_MEMBERS = {"__doc__", "__module__", "__dict__", "__weakref__", "__repr__", "__str__",
                   "__hash__"}
PYBIND_FUNCTION_TYPES = ("builtin_function_or_method", "instancemethod")


def _is_pybind_function(value) -> bool:
    if isinstance(value, staticmethod):
        value = value.__func__
    return type(value).__name__ in PYBIND_FUNCTION_TYPES


def runtime_classes() -> Dict[str, type]:
    return {name: value for name, value in vars(_flexarm).items()
            if isinstance(value, type) and not name.startswith("__")}


def runtime_functions() -> Dict[str, object]:
    return {name: value for name, value in vars(_flexarm).items()
            if _is_pybind_function(value) and not name.startswith("__")}


def runtime_members(cls: type) -> Dict[str, object]:
    """A class's own members that a stub declares: public ones, a real constructor, and the
    special methods the bindings define (__len__, ...). Inherited ones belong to the base."""
    members = {}
    for name, value in vars(cls).items():
        if name in IGNORED_MEMBERS:
            continue
        if name.startswith("__") and name.endswith("__"):
            # pybind11 gives a class without py::init an __init__ that raises "No constructor
            # defined!" (a slot wrapper, not a pybind function): no constructor to stub.
            if not _is_pybind_function(value):
                continue
        elif name.startswith("_"):
            continue
        members[name] = value
    return members


def reexported_names() -> Dict[str, str]:
    """flexarm.__all__'s names whose object is one of _flexarm's: name -> its _flexarm name."""
    found = {}
    for name in flexarm.__all__:
        value = getattr(flexarm, name)
        owners = [own for own, candidate in vars(_flexarm).items() if candidate is value]
        if owners:
            found[name] = name if name in owners else owners[0]
    return found


# ---- Tests -------------------------------------------------------------------------------------

def test_signature_parser_reads_pybind_docs():
    simple = parse_pybind_signature(
        "f(model: flexarm._flexarm.Model, q: numpy.ndarray[numpy.float64[m, 1]], "
        "source: str = '<a, b>', *, tol: float = 1e-08, x: Optional[List[int]] = None) -> dict",
        "f")
    assert simple == [Param("model", "positional"), Param("q", "positional"),
                      Param("source", "positional", "<a, b>"),
                      Param("tol", "keyword_only", 1e-8), Param("x", "keyword_only", None)]
    assert parse_pybind_signature("g(a: int, /, b: object = <object at 0x1>) -> None", "g") == [
        Param("a", "positional_only"), Param("b", "positional", UNKNOWN)]

    class Overloaded:
        __doc__ = ("h(*args, **kwargs)\nOverloaded function.\n\n"
                   "1. h(self: X, t: float) -> float\n\nOne.\n\n"
                   "2. h(self: X, t: numpy.ndarray[numpy.float64], scale: float = 2.0) -> dict\n")

    assert runtime_signatures(Overloaded, "h", method=True) == [
        [Param("t", "positional")], [Param("t", "positional"), Param("scale", "positional", 2.0)]]


def test_py_typed_marks_the_package():
    assert os.path.isfile(os.path.join(os.path.dirname(_stub_path()), "py.typed"))


def test_every_reexported_name_has_a_stub(stub):
    reexported = reexported_names()
    # Sanity: the lookup finds the extension's names (not a vacuous pass).
    assert {"Model", "mass_matrix", "Shaper", "PD", "InputError"} <= set(reexported)
    missing = sorted(name if name == own else f"{name} (_flexarm.{own})"
                     for name, own in reexported.items()
                     if own not in stub.classes and own not in stub.functions)
    assert not missing, f"re-exported from _flexarm without a stub: {', '.join(missing)}"
    assert "__version__" in stub.variables


def test_every_public_name_of_the_extension_has_a_stub(stub):
    public = set(runtime_classes()) | set(runtime_functions())
    missing = sorted(name for name in public if not name.startswith("_") and
                     name not in stub.names)
    assert not missing, f"_flexarm names without a stub: {', '.join(missing)}"


def test_stubs_declare_nothing_the_extension_lacks(stub):
    stale = []
    for name in sorted(stub.names):
        if hasattr(_flexarm, name):
            continue
        # Only private, type-only helpers (aliases, TypedDicts) may exist in the stub alone.
        if name.startswith("_") and name not in stub.functions:
            continue
        stale.append(name)
    for name, declared in sorted(stub.classes.items()):
        cls = getattr(_flexarm, name, None)
        if cls is None:
            continue
        stale += [f"{name}.{member}" for member in sorted(declared.members)
                  if not hasattr(cls, member)]
    assert not stale, f"stubbed but not in the extension: {', '.join(stale)}"


def test_function_parameters_match_the_bindings(stub):
    problems = []
    checked = 0
    for name, nodes in sorted(stub.functions.items()):
        function = getattr(_flexarm, name, None)
        if function is None:
            continue
        runtime = runtime_signatures(function, name, method=False)
        problems += compare(name, runtime, nodes, method=False)
        checked += 1
    assert checked >= 20  # not a vacuous pass
    assert not problems, "\n".join(problems)


def test_method_parameters_match_the_bindings(stub):
    problems = []
    checked = 0
    for class_name, declared in sorted(stub.classes.items()):
        cls = getattr(_flexarm, class_name, None)
        if cls is None:
            continue
        for name, nodes in sorted(declared.methods.items()):
            own = vars(cls).get(name)
            if own is None or not _is_pybind_function(own):
                continue  # inherited (checked on its class) or not a binding
            static = isinstance(own, staticmethod)
            if static != (name in declared.static):
                problems.append(f"{class_name}.{name}: static in "
                                f"{'the bindings' if static else 'the stub'} only")
                continue
            runtime = runtime_signatures(getattr(cls, name), name, method=not static)
            problems += compare(f"{class_name}.{name}", runtime, nodes, method=not static)
            checked += 1
    assert checked >= 20  # not a vacuous pass
    assert not problems, "\n".join(problems)


def compare(qualified: str, runtime: List[List[Param]], nodes: List[ast.FunctionDef],
            method: bool) -> List[str]:
    """Mismatches between a binding's signature(s) and its stub's `def`s.

    A binding overloaded in C++ needs one @overload per pybind11 overload, in order; a stub may
    also split one binding into @overloads for typing (scalar in, scalar out), each with the
    binding's own parameters.
    """
    stubbed = [stub_signature(node, method) for node in nodes]
    overloads = ["overload" in _decorators(node) for node in nodes]
    if len(nodes) > 1 and not all(overloads):
        return [f"{qualified}: several stub defs without @overload on each"]
    if len(runtime) > 1:
        if len(stubbed) != len(runtime):
            return [f"{qualified}: {len(runtime)} overloads in the bindings, "
                    f"{len(stubbed)} in the stub"]
        pairs = list(zip(runtime, stubbed))
    else:
        pairs = [(runtime[0], params) for params in stubbed]
    problems = []
    for bound, declared in pairs:
        why = signature_mismatch(bound, declared)
        if why:
            problems.append(f"{qualified}: {why}: stub {describe(declared)}, "
                            f"bindings {describe(bound)}")
    return problems


def test_class_members_and_bases_match(stub):
    problems = []
    classes = runtime_classes()
    for class_name, cls in sorted(classes.items()):
        if class_name.startswith("_"):
            continue
        declared = stub.classes.get(class_name)
        if declared is None:
            problems.append(f"{class_name}: no stub class")
            continue
        bases = [base.__name__ for base in cls.__bases__
                 if base.__name__ not in ("pybind11_object", "object")]
        if declared.bases != bases:
            problems.append(f"{class_name}: bases {declared.bases} in the stub, {bases} at run "
                            "time")
        for name, value in sorted(runtime_members(cls).items()):
            where = f"{class_name}.{name}"
            if isinstance(value, property):
                if name in declared.methods:
                    problems.append(f"{where}: a property stubbed as a method")
                elif name not in declared.properties:
                    problems.append(f"{where}: property missing from the stub")
                elif declared.properties[name] != (value.fset is not None):
                    problems.append(f"{where}: {'writable' if value.fset else 'read-only'} at "
                                    "run time, not so in the stub")
            elif name not in declared.methods:
                problems.append(f"{where}: method missing from the stub")
        if "__init__" in declared.methods and "__init__" not in runtime_members(cls):
            problems.append(f"{class_name}.__init__: stubbed, but the class has no constructor")
    assert not problems, "\n".join(problems)


def test_every_stub_item_is_annotated_and_documented(stub):
    problems = []

    def check_function(node: ast.FunctionDef, where: str, method: bool):
        if not ast.get_docstring(node):
            problems.append(f"{where}: no docstring")
        arguments = node.args
        every = arguments.posonlyargs + arguments.args + arguments.kwonlyargs
        every += [a for a in (arguments.vararg, arguments.kwarg) if a is not None]
        for k, argument in enumerate(every):
            if argument.annotation is None and not (method and k == 0):
                problems.append(f"{where}: {argument.arg} not annotated")
        if node.returns is None:
            problems.append(f"{where}: no return annotation")

    for name, nodes in stub.functions.items():
        for node in nodes:
            check_function(node, name, method=False)
    for class_name, declared in stub.classes.items():
        if not class_name.startswith("_") and not ast.get_docstring(declared.node):
            problems.append(f"{class_name}: no docstring")
        for item in declared.node.body:
            if isinstance(item, ast.FunctionDef):
                static = "staticmethod" in _decorators(item)
                check_function(item, f"{class_name}.{item.name}", method=not static)
    assert not problems, "\n".join(problems)


def test_stub_annotations_resolve(stub, stub_source):
    # Run the stub as a module (annotations kept as text) and evaluate every annotation in it,
    # so that a misspelt type or a missing import fails here rather than in an editor.
    namespace: dict = {"__name__": "flexarm_stub_check"}
    code = compile(stub_source, _stub_path(), "exec",
                   flags=__future__.annotations.compiler_flag, dont_inherit=True)
    exec(code, namespace)  # noqa: S102 - our own stub file: definitions only
    annotations = [node for node in ast.walk(stub.tree)
                   if isinstance(node, (ast.arg, ast.AnnAssign, ast.FunctionDef))]
    problems = []
    for node in annotations:
        expression = node.returns if isinstance(node, ast.FunctionDef) else node.annotation
        if expression is None:
            continue
        text = ast.unparse(expression)
        try:
            eval(compile(ast.Expression(expression), _stub_path(), "eval"), namespace)  # noqa
        except Exception as error:  # noqa: BLE001 - report every kind of failure
            problems.append(f"line {expression.lineno}: {text}: {type(error).__name__}: {error}")
    assert not problems, "\n".join(problems)
