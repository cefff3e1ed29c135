"""Params recorded and printed as a digest still decide reruns by every value."""

import pickle

from camless.params_digest import Digest, digest


def test_the_repr_is_short_and_changes_with_any_nested_value():
    big = {"model": {"valves": {f"v{i}": {"lift_mm": 8.0, "open_cad": i} for i in range(50)}}}
    d = digest(big)
    assert len(repr(big)) > 2000 and len(repr(d)) < 40
    assert repr(d).startswith("<science sha256:")
    changed = {"model": {"valves": {**big["model"]["valves"],
                                    "v7": {"lift_mm": 8.0, "open_cad": 8}}}}
    assert repr(digest(changed)) != repr(d)
    assert repr(digest(dict(reversed(list(big.items()))))) == repr(d)  # key order is no change


def test_it_is_the_dictionary_for_the_script():
    d = Digest({"a": 1, "b": [1.5, 2]}, "settings")
    assert d.label == "settings" and repr(d).startswith("<settings sha256:")
    back = pickle.loads(pickle.dumps(d, protocol=4))  # as the job's script receives it
    assert type(back) is dict and back == {"a": 1, "b": [1.5, 2]}

