"""Whatever bytes a skill file holds, the front end answers with diagnostics, never a traceback."""

from __future__ import annotations

from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sctc.paths import skills_dir
from sctc.verify import check_file

POUR = (skills_dir() / "pour_water.sct").read_bytes()
SETTINGS = settings(
    max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)


def _check_bytes(tmp_path: Path, data: bytes, suffix: str = ".sct"):
    p = tmp_path / f"skill{suffix}"
    p.write_bytes(data)
    res = check_file(p)
    for d in res.diagnostics:
        assert d.code and d.message
        if d.severity == "error":
            assert d.span is not None and d.span.line >= 0
    return res


@SETTINGS
@given(st.binary(max_size=400))
def test_random_bytes(tmp_path, data):
    _check_bytes(tmp_path, data)
    _check_bytes(tmp_path, data, ".yaml")


@SETTINGS
@given(
    st.text(
        alphabet=st.sampled_from(list("skill phase map constrain ->()[],.:=<>#\n  x1z0.4cmdeg")),
        max_size=300,
    )
)
def test_token_soup(tmp_path, text):
    _check_bytes(tmp_path, text.encode())


@SETTINGS
@given(st.integers(0, len(POUR)), st.integers(0, 255), st.integers(0, 3))
def test_mutated_skill(tmp_path, pos, byte, mode):
    data = bytearray(POUR)
    if mode == 0:
        data = data[:pos]  # truncated
    elif mode == 1 and pos < len(data):
        data[pos] = byte  # flipped byte
    elif mode == 2:
        data[pos:pos] = bytes([byte])  # inserted byte
    else:
        del data[pos : pos + 7]
    res = _check_bytes(tmp_path, bytes(data))
    (tmp_path / "lib").mkdir(exist_ok=True)
    assert res is not None


def test_pathological_files(tmp_path):
    cases = {
        "empty.sct": b"",
        "nul.sct": b"skill s()\x00\n",
        "deep_parens.sct": b"skill s()\n  phase a initial\n    constrain ee.z <= "
        + b"(" * 20000
        + b"1"
        + b")" * 20000
        + b"\n",
        "deep_brackets.sct": b"[" * 20000,
        "deep_not.sct": b"skill s()\n  phase a initial\n    -> b when "
        + b"not " * 20000
        + b"trigger\n",
        "deep_indent.sct": b"".join(b" " * i + b"phase p\n" for i in range(0, 4000, 2)),
        "big.sct": b"# " + b"x" * (10 * 1024 * 1024) + b"\n",
        "bad_utf8.sct": b"skill s()\n  phase \xc3\x28 initial\n",
        "latin1.yaml": "input_mapping: [caf\xe9]".encode("latin-1"),
        "deep.yaml": b"a: " + b"[" * 20000 + b"]" * 20000,
        "deep_map.yaml": b"".join(b"  " * i + b"k:\n" for i in range(3000)),
        "python_tag.yaml": b"input_mapping: !!python/object/apply:os.system ['touch /tmp/pwned']\n",
        "bomb.yaml": b"a: &a [x,x,x,x,x,x,x,x,x]\n"
        + b"".join(
            f"{c}: &{c} [".encode() + b",".join([f"*{p}".encode()] * 9) + b"]\n"
            for p, c in zip("abcdefgh", "bcdefghi")
        )
        + b"input_mapping: *i\n",
        "multi_doc.yaml": b"a: 1\n---\nb: 2\n",
        "scalar.yaml": b"42\n",
        "list.yaml": b"- 1\n- 2\n",
    }
    for name, data in cases.items():
        p = tmp_path / name
        p.write_bytes(data)
        res = check_file(p)
        errors = [d for d in res.diagnostics if d.severity == "error"]
        assert errors, name
        assert all(d.span is not None for d in errors), name
    assert not Path("/tmp/pwned").exists()


def test_a_yaml_text_is_parsed_once_and_its_errors_each_time(monkeypatch):
    import pytest

    from sctc import located_yaml as ly

    monkeypatch.setattr(ly, "_PARSED", {})
    text = "a: [1, 2]\nb: {c: x}\n"
    first = ly.load_located(text, "w.yaml")
    assert ly.load_located(text, "w.yaml") is first
    other = ly.load_located(text, "v.yaml")  # another file: its own spans
    assert other is not first and other.span.path == "v.yaml"
    assert first.get("a").value[1].value == 2 and first.get("b").span.line == 2
    for _ in range(2):
        with pytest.raises(ly.YamlError, match="not valid YAML"):
            ly.load_located("a: [1,\n", "bad.yaml")
