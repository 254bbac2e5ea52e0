"""The hostile-input table (tests/fuzz/hostile_inputs.py) in the test suite:
every entry over the Python API, the command line and the input and output
files is refused cleanly (a typed error naming the argument; exit status 2
and one error line) or accepted with a correct result.  Entries marked
``known`` are findings owned by other work, counted but not failed."""
import importlib.util
import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SPEC = importlib.util.spec_from_file_location(
    "hostile_inputs", os.path.join(HERE, "..", "fuzz", "hostile_inputs.py"))
hostile = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(hostile)


@pytest.mark.parametrize("surface", sorted(hostile.SURFACES))
def test_every_hostile_input_is_handled_cleanly(surface, tmp_path):
    results = hostile.run([surface], str(tmp_path))
    assert len(results) > 20
    bad = [f"{e.label} | {outcome} | {detail}" for e, outcome, detail in results
           if outcome not in hostile.GOOD and not e.known]
    assert not bad, "\n".join(bad)


def test_the_table_classifies_each_outcome():
    E = hostile.Entry
    import wheelrail as wr

    def refuse():
        raise wr.WrValueError("speed = -1: must be positive")

    cases = [(E("t", "clean", refuse, "speed"), "clean"),
             (E("t", "unnamed", refuse, "length"), "unnamed"),
             (E("t", "accepted", lambda: 1, "x"), "accepted impossible"),
             (E("t", "ok", lambda: 1, expect="accept", check=lambda r: r == 1), "accepted correct"),
             (E("t", "wrong", lambda: 2, expect="accept", check=lambda r: r == 1), "silent wrong"),
             (E("t", "tb", lambda: {}["k"], "k"), "traceback")]
    for entry, outcome in cases:
        assert hostile.classify(entry)[0] == outcome, entry.label
