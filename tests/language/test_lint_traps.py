"""Traps skill authors fall into, caught by the linter where they are written."""

from __future__ import annotations

from sctc.verify import check_file

AUTO = """\
import "lib/motion.sct"

skill wait_then(obj: object)
  interface: x1, x2, x3, trigger
  phase go initial
    use translate()
    -> lift when auto done
  phase lift
    auto move ee.z by 5 cm within 1 s
    -> done success when auto done
"""


def test_auto_done_without_an_auto_move_is_flagged_where_it_is_written(tmp_path):
    p = tmp_path / "auto.sct"
    p.write_text(AUTO)
    r = check_file(p)
    (w,) = [d for d in r.diagnostics if d.code == "auto-done-without-auto"]
    assert (w.span.line, w.span.column) == (7, 18) and "phase `go`" in w.message
    assert r.skill is not None  # a warning: `lift`, which has its auto move, is not flagged
