"""The Python package is layered: binding -> model -> solvers -> files ->
studies -> facade -> command line.  No module imports a module of a higher
layer (at import time or inside a function), the imports within a layer
have no cycle, and each module imports in a fresh interpreter, in layer
order, without loading anything above its own layer."""
import ast
import json
import os
import subprocess
import sys

import wheelrail

PKG = os.path.dirname(wheelrail.__file__)

# Every module of the package, by layer (lowest first).  A new module must
# be placed here, which is where its layer is decided.
LAYERS = [
    ("binding", ["_wr", "errors", "memory", "_native", "checks", "atomicfile", "inputfile", "defaults",
                 "provided"]),
    ("model", ["laws", "track", "params", "vehicle", "sourcekinds"]),
    ("solvers", ["stability", "spectra", "roughness", "defects", "green", "impacts", "contact", "finite",
                 "decay", "critical", "features", "quantities", "impactref", "multiwheel_linear", "train",
                 "radiation", "contact_filter", "roughness_spectra", "noise", "simulation", "moving_load_beam",
                 "moving_load_step", "analytic_moving_load", "stretch", "stretch_run"]),
    ("files", ["trackfile", "finitefile", "fitdata", "fitfiles", "defectfile", "vehiclefile",
               "cnossos"]),
    ("studies", ["damping_fit", "sweep", "evaluation", "sensitivity", "sensitivity_plot", "calibrate",
                 "calibrate_plot", "noise_sweep", "noise_plot"]),
    ("facade", ["__init__"]),
    ("command line", ["cli.common", "cli.finite_options", "cli.defect_options", "cli.vehicle_options",
                      "cli.cmd_decay_rate", "cli.cmd_green",
                      "cli.cmd_receptance", "cli.cmd_report", "cli.cmd_roughness", "cli.cmd_run",
                      "cli.cmd_fit", "cli.cmd_fit_damping", "cli.cmd_sensitivity", "cli.cmd_noise",
                      "cli.cmd_stretch", "cli.stretch_options",
                      "cli.__init__", "cli.__main__"]),
]
LAYER = {m: i for i, (_, mods) in enumerate(LAYERS) for m in mods}


def _module_files():
    out = {}
    for root, _, files in os.walk(PKG):
        for f in files:
            if f.endswith(".py"):
                rel = os.path.relpath(os.path.join(root, f), PKG)[:-3].replace(os.sep, ".")
                out[rel] = os.path.join(root, f)
    return out


def _imports(name, path):
    """The package modules that `name` imports anywhere in its source."""
    pkg = name.rsplit(".", 1)[0] if "." in name else ""
    if name.endswith("__init__"):
        pkg = name[:-len("__init__")].rstrip(".")
    found = set()
    for node in ast.walk(ast.parse(open(path, encoding="utf-8").read())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".") if pkg else []
                base = base[:len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            elif node.module and node.module.startswith("wheelrail"):
                mod = node.module[len("wheelrail"):].lstrip(".")
            else:
                continue
            # "from . import x" and "from .cli import x" may name modules
            for alias in node.names:
                sub = f"{mod}.{alias.name}" if mod else alias.name
                found.add(sub if sub in LAYER else (mod or "__init__"))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("wheelrail."):
                    found.add(alias.name[len("wheelrail."):])
    known = {m if m in LAYER else f"{m}.__init__" for m in found}
    return {m for m in known if m != name}


def test_every_module_has_a_layer():
    assert set(_module_files()) == set(LAYER) - {"_wr"}


def test_no_module_imports_a_higher_layer_and_no_cycles():
    graph = {name: _imports(name, path) for name, path in _module_files().items()}
    for name, deps in graph.items():
        for d in deps:
            assert d in LAYER, (name, d)
            assert LAYER[d] <= LAYER[name], (f"{name} ({LAYERS[LAYER[name]][0]}) imports {d} "
                                             f"({LAYERS[LAYER[d]][0]})")
    state = {}

    def visit(n, path):
        if state.get(n) == "done":
            return
        assert state.get(n) != "open", "import cycle: " + " -> ".join(path + [n])
        state[n] = "open"
        for d in graph.get(n, ()):
            visit(d, path + [n])
        state[n] = "done"

    for n in graph:
        visit(n, [])


def test_import_in_layer_order_loads_nothing_higher():
    # the package object is made without running __init__, so that
    # importing one module loads only what that module needs
    order = [m for _, mods in LAYERS[:5] for m in mods]
    script = f"""
import importlib, importlib.util, json, sys
spec = importlib.util.spec_from_file_location("wheelrail", {os.path.join(PKG, "__init__.py")!r},
                                              submodule_search_locations=[{PKG!r}])
sys.modules["wheelrail"] = importlib.util.module_from_spec(spec)
seen = {{}}
for m in {order!r}:
    importlib.import_module("wheelrail." + m)
    seen[m] = sorted(k[len("wheelrail."):] for k in sys.modules if k.startswith("wheelrail."))
print(json.dumps(seen))
"""
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         check=True).stdout
    for m, loaded in json.loads(out).items():
        # _wr.lib and _wr.ffi are the extension's own entries
        higher = [x for x in loaded if LAYER[x.split(".")[0] if x.startswith("_wr") else x]
                  > LAYER[m]]
        assert not higher, f"importing {m} loaded {higher}"


def test_the_old_kernel_name_stays():
    assert wheelrail.kernel_from_table == wheelrail.Kernel.from_table  # the old name


def test_kernel_from_table_builds_a_kernel_of_the_class():
    import numpy as np
    table = np.arange(10.0).reshape(2, 5) * 1e-10
    k = wheelrail.Kernel.from_table(table, dt=1e-4, step=0.006)
    assert type(k) is wheelrail.Kernel and np.array_equal(k.table, table)
    assert (k.dt, k.step, k.speed, k.memory) == (1e-4, 0.006, 0.006 / 1e-4, 4 * 1e-4)
    assert np.array_equal(k.phases, [0.0, 0.006]) and np.isnan(k.period)
