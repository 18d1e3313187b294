"""The blocks of a skill in the paper's YAML (its Listings 1 and 2): input mappings,
active constraints with their softness, manifolds, auxiliary functions, guards and
controller settings, each to the skill AST with the units attached. Both dialects use them
(:mod:`sctc.frontend.yamlskill.listing`, :mod:`sctc.frontend.yamlskill.skill_file`)."""

from __future__ import annotations

from sctc.diagnostics import did_you_mean
from sctc.frontend.parse import ast as A
from sctc.frontend.yamlskill.values import (
    BUILTIN,
    DOF_UNITS,
    _channel,
    _fail,
    _frame_ref,
    _num,
    _sct_expr,
    _sct_guard,
    _sct_stmt,
    _show,
    _six,
)
from sctc.ir import DOFS, Span
from sctc.located_yaml import LV
from sctc.objects.db import ObjectDB


class Blocks:
    def __init__(self, path: str, db: ObjectDB):
        self.path = path
        self.db = db
        self.roles: dict[str, tuple[str, bool]] = {}
        self.listing = False  # the paper's listings: the classes named are the roles

    # ------------------------------------------------------------------ mappings
    def mappings(self, v: LV) -> list[A.Stmt]:
        if not v.is_list:
            _fail("yaml-type", "input_mapping is a list of mappings", v.span)
        out: list[A.Stmt] = []
        for entry in v.value:
            if isinstance(entry.value, str):
                out.append(_sct_stmt(LV("map " + entry.value, entry.span)))
                continue
            if not entry.is_map:
                _fail(
                    "yaml-type", "each mapping is a mapping with `frame` and `mapping`", entry.span
                )
            unknown = set(entry.value) - {"frame", "mapping", "scaling", "auxiliary_functions"}
            if unknown:
                k = sorted(unknown)[0]
                _fail(
                    "yaml-key",
                    f"unknown key `{k}` in an input mapping",
                    entry.key_span(k),
                    did_you_mean(k, ["frame", "mapping", "scaling", "auxiliary_functions"]),
                )
            frame = _frame_ref(self._need(entry, "frame"))
            self._note_role(frame)
            mapping = _six(entry.get("mapping"), "mapping")
            scaling = _six(entry.get("scaling"), "scaling") if entry.get("scaling") else None
            aux = entry.get("auxiliary_functions")
            for i, m in enumerate(mapping):
                x = m.value
                if x in (0, None, "x", "0"):
                    continue
                scale = None
                if scaling is not None:
                    sv = scaling[i].value
                    if isinstance(sv, bool) or not isinstance(sv, (int, float)):
                        _fail("yaml-type", "scaling holds numbers", scaling[i].span)
                    if sv == 0:
                        continue
                    if sv != 1:
                        scale = _num(scaling[i])
                target = A.Ref(frame.parts + (DOFS[i],), m.span)
                if not isinstance(x, str):
                    _fail(
                        "yaml-type",
                        f"mapping entries are 0, an input (x_1) or an auxiliary "
                        f"function's name, not {_show(x)}",
                        m.span,
                    )
                if x.startswith("x_") or x.startswith("x") and x[1:].isdigit():
                    source: A.Expr = A.Ref((_channel(x),), m.span)
                elif x.startswith("-x"):
                    source = A.UnOp("-", A.Ref((_channel(x[1:]),), m.span), m.span)
                else:
                    source = self.aux_mapping(x, aux, m.span)
                out.append(A.MapStmt(source, target, scale, m.span))
        return out

    def aux_mapping(self, name: str, aux: LV | None, span: Span) -> A.Expr:
        if aux is None or name not in (aux.value or {}):
            _fail(
                "undefined-name",
                f"`{name}` is neither an input nor an auxiliary function",
                span,
                did_you_mean(name, (aux.value if aux is not None else {}) or {}),
            )
        spec = aux.value[name]
        fn = self._need(spec, "function")
        if fn.value != "normalized_scalar":
            _fail(
                "unknown-function",
                f"unknown mapping function `{fn.value}`",
                fn.span,
                "mapping functions: normalized_scalar",
            )
        tf = _frame_ref(self._need(spec, "target_frame"), "target_frame")
        self._note_role(tf)
        if len(tf.parts) != 3:
            _fail("yaml-frame", "target_frame names an axis: [object, frame, X]", tf.span)
        mapping = _six(spec.get("mapping"), "mapping")
        scaling = _six(spec.get("scaling"), "scaling") if spec.get("scaling") else None
        chans, scales = [], []
        for i, m in enumerate(mapping[:3]):
            if m.value in (0, None, "0", "x"):
                continue
            chans.append(A.Arg(A.Ref((_channel(str(m.value)),), m.span)))
            scales.append(scaling[i] if scaling is not None else LV(1, m.span))
        args = list(chans) + [A.Arg(tf, key="along")]
        values = [s.value for s in scales]
        if values and all(v == values[0] for v in values):
            if values[0] != 1:
                args.append(A.Arg(_num(scales[0]), key="scale"))
        elif values:
            args.append(A.Arg(A.Vec(tuple(_num(s) for s in scales), None, span), key="scale"))
        return A.Call("normalized_scalar", tuple(args), span)

    # ------------------------------------------------------------------ constraints
    def constraints(self, v: LV) -> list[A.Stmt]:
        if not v.is_list:
            _fail("yaml-type", "active_constraints is a list of constraints", v.span)
        out: list[A.Stmt] = []
        for entry in v.value:
            if isinstance(entry.value, str):
                if entry.value.startswith("use "):
                    out.append(_sct_stmt(entry))
                else:
                    out.append(_sct_stmt(LV("constrain " + entry.value, entry.span)))
                continue
            if not entry.is_map:
                _fail(
                    "yaml-type",
                    "each constraint is a mapping with `frame` and `mapping`",
                    entry.span,
                )
            if "manifold" in entry.value:
                out.append(self.manifold(entry))
                continue
            frame = _frame_ref(self._need(entry, "frame"))
            self._note_role(frame)
            soft = self.softness(entry)
            mapping = _six(entry.get("mapping"), "mapping")
            aux = entry.get("auxiliary_functions")
            for i, m in enumerate(mapping):
                x = m.value
                if x in ("x", None):
                    continue
                dof = DOFS[i]
                lhs = A.Ref(frame.parts + (dof,), m.span)
                if isinstance(x, (int, float)) and not isinstance(x, bool):
                    out.append(
                        A.ConstrainStmt(lhs, "=", _num(m, DOF_UNITS[dof]), None, soft, m.span)
                    )
                elif isinstance(x, str):
                    out.append(self.aux_constraint(x, aux, frame, dof, soft, m.span))
                else:
                    _fail(
                        "yaml-type",
                        f"constraint entries are x (free), a number or an "
                        f"auxiliary function's name, not {_show(x)}",
                        m.span,
                    )
        return out

    def softness(self, entry: LV) -> A.SoftSpec | None:
        soft = entry.get("soft")
        weight = entry.get("weight")
        prio = entry.get("priority")
        if soft is None and weight is None and prio is None:
            return None
        is_soft = bool(soft.value) if soft is not None else weight is not None
        return A.SoftSpec(
            is_soft,
            _num(weight) if weight is not None and is_soft else None,
            _num(prio) if prio is not None else None,
            entry.span,
        )

    def aux_constraint(
        self, name: str, aux: LV | None, frame: A.Ref, dof: str, soft: A.SoftSpec | None, span: Span
    ) -> A.Stmt:
        if aux is None or name not in (aux.value or {}):
            _fail(
                "undefined-name",
                f"`{name}` is neither `x`, a number nor an auxiliary function",
                span,
                did_you_mean(name, (aux.value if aux is not None else {}) or {}),
            )
        spec = aux.value[name]
        fn = self._need(spec, "function")
        ref = _frame_ref(spec.get("reference")) if spec.get("reference") is not None else frame
        self._note_role(ref)
        relative = None if ref.parts == frame.parts else ref
        scaling = _six(spec.get("scaling"), "scaling") if spec.get("scaling") else None
        terms: list[A.Expr] = []
        if scaling is None:
            terms = [A.Ref(frame.parts + (dof,), span)]
        else:
            for j, s in enumerate(scaling):
                sv = s.value
                if isinstance(sv, bool) or not isinstance(sv, (int, float)):
                    _fail("yaml-type", "scaling holds numbers", s.span)
                if sv == 0:
                    continue
                r = A.Ref(frame.parts + (DOFS[j],), s.span)
                terms.append(r if sv == 1 else A.BinOp("*", _num(s), r, s.span))
            if not terms:
                _fail("yaml-vector", "the scaling selects no DoF", spec.get("scaling").span)
        lhs = terms[0]
        for t in terms[1:]:
            lhs = A.BinOp("+", lhs, t, span)
        unit = DOF_UNITS[dof] if len(terms) == 1 else None
        f = fn.value
        if f == "stay_within_range":
            rng = self._need(spec, "range")
            if not rng.is_list or len(rng.value) != 2:
                _fail("bad-range", "range is [lo, hi]", rng.span)
            lo, hi = (_num(x, unit) for x in rng.value)
            return A.ConstrainStmt(lhs, "in", A.Vec((lo, hi), None, rng.span), relative, soft, span)
        if f == "fixed":
            return A.ConstrainStmt(
                lhs, "=", _num(self._need(spec, "value"), unit), relative, soft, span
            )
        if f in ("ramp", "polynomial"):
            inp = self.quantity(self._need(spec, "input"))
            if f == "ramp":
                pts = self._need(spec, "points")
                if (
                    not pts.is_list
                    or len(pts.value) != 2
                    or not all(p.is_list and len(p.value) == 2 for p in pts.value)
                ):
                    _fail("bad-call", "points is [[x0, y0], [x1, y1]]", pts.span)
                args = [A.Arg(inp)] + [
                    A.Arg(_num(p.value[0]), pair=_num(p.value[1], unit)) for p in pts.value
                ]
                rhs: A.Expr = A.Call("ramp", tuple(args), span)
            else:
                cs = self._need(spec, "coefficients")
                if not cs.is_list or not cs.value:
                    _fail("bad-call", "coefficients is a list of numbers", cs.span)
                rhs = A.Call("poly", tuple([A.Arg(inp)] + [A.Arg(_num(c)) for c in cs.value]), span)
            return A.ConstrainStmt(lhs, "=", rhs, relative, soft, span)
        _fail(
            "unknown-function",
            f"unknown constraint function `{f}`",
            fn.span,
            did_you_mean(str(f), ["stay_within_range", "fixed", "ramp", "polynomial"])
            or "constraint functions: stay_within_range, fixed, ramp, polynomial",
        )

    def manifold(self, entry: LV) -> A.Stmt:
        kind = entry.value["manifold"]
        frame = _frame_ref(self._need(entry, "frame"))
        self._note_role(frame)
        rel_v = entry.get("relation")
        rel = "inside" if rel_v is None else str(rel_v.value)
        if rel not in ("inside", "on", "outside"):
            _fail("yaml-value", "relation is inside, on or outside", entry.span)
        args = []
        for k, v in entry.value.items():
            if k in ("manifold", "frame", "relation", "soft", "weight", "priority"):
                continue
            if k in ("apex", "center") or (k == "frame_of"):
                r = _frame_ref(v)
                self._note_role(r)
                args.append(A.Arg(r, key=k))
            elif k == "axis":
                if v.is_list:
                    r = _frame_ref(v)
                    self._note_role(r)
                    args.append(A.Arg(r, key=k))
                else:
                    s = str(v.value).lower()
                    neg = s.startswith("-")
                    ref: A.Expr = A.Ref((s.lstrip("-+"),), v.span)
                    args.append(A.Arg(A.UnOp("-", ref, v.span) if neg else ref, key=k))
            elif k in ("lo", "hi"):
                if not v.is_list:
                    _fail("bad-vector", f"{k} is [x, y, z]", v.span)
                args.append(A.Arg(A.Vec(tuple(_num(x) for x in v.value), "m", v.span), key=k))
            elif k == "reference":
                r = _frame_ref(v)
                self._note_role(r)
                args.insert(0, A.Arg(r))
            else:
                unit = "rad" if k == "half_angle" else "m"
                args.append(A.Arg(_num(v, unit), key=k))
        call = A.Call(str(kind.value), tuple(args), kind.span)
        lhs = A.Ref(frame.parts + ("position",), frame.span)
        return A.ConstrainStmt(lhs, rel, call, None, self.softness(entry), entry.span)

    # ------------------------------------------------------------------ quantities, guards
    def quantity(self, v: LV) -> A.Expr:
        """``{distance: {frames: [[a, f], [b, f]], dofs: [x, y]}}``, ``time_in_phase``..."""
        if isinstance(v.value, str):
            if v.value == "time_in_phase":
                return A.Ref(("time_in_phase",), v.span)
            return _sct_expr(v)
        if not v.is_map or len(v.value) != 1:
            _fail(
                "yaml-quantity",
                "a quantity is `time_in_phase`, {distance: ...}, {force: ...} "
                "or an expression string",
                v.span,
            )
        ((k, body),) = v.value.items()
        if k == "distance":
            frames = self._need(body, "frames")
            if not frames.is_list or len(frames.value) != 2:
                _fail("yaml-frame", "distance needs frames: [[a, f], [b, f]]", frames.span)
            a, b = (_frame_ref(f) for f in frames.value)
            self._note_role(a)
            self._note_role(b)
            args = [A.Arg(a), A.Arg(b)]
            dofs = body.get("dofs")
            if dofs is not None:
                names = [str(d.value) for d in dofs.value] if dofs.is_list else [str(dofs.value)]
                if all(n in ("x", "y", "z") for n in names):
                    args.append(A.Arg(A.Ref(("".join(names),), dofs.span)))
                elif len(names) == 1:
                    args.append(A.Arg(A.Ref((names[0],), dofs.span)))
                else:
                    _fail(
                        "bad-dofs",
                        "dofs are some of x, y, z, or one of position, orientation, all",
                        dofs.span,
                    )
            w = body.get("weights")
            if w is not None:
                args.append(
                    A.Arg(A.Vec(tuple(_num(x) for x in w.value), None, w.span), key="weights")
                )
            return A.Call("distance", tuple(args), v.span)
        if k == "force":
            if body.value in ("magnitude", None):
                return A.Call("force", (), v.span)
            r = _frame_ref(body)
            self._note_role(r)
            return A.Call("force", (A.Arg(r),), v.span)
        if k == "time_in_phase":
            return A.Ref(("time_in_phase",), v.span)
        _fail(
            "yaml-quantity",
            f"unknown quantity `{k}`",
            v.span,
            did_you_mean(k, ["distance", "force", "time_in_phase"]),
        )

    def guard(self, v: LV) -> A.GuardNode:
        if isinstance(v.value, str):
            if v.value in ("trigger", "auto_done", "auto done"):
                return A.GWord(
                    "auto done" if v.value.startswith("auto") else "trigger", None, v.span
                )
            return _sct_guard(v)
        if not v.is_map:
            _fail("yaml-guard", "a condition is a string or a mapping", v.span)
        d = v.value
        for op in ("all", "any"):
            if op in d:
                items = d[op]
                if not items.is_list or not items.value:
                    _fail("yaml-guard", f"`{op}` takes a list of conditions", items.span)
                return A.GBool(
                    "and" if op == "all" else "or",
                    tuple(self.guard(x) for x in items.value),
                    v.span,
                )
        if "not" in d:
            return A.GBool("not", (self.guard(d["not"]),), v.span)
        for w in ("grasped", "released"):
            if w in d:
                return A.GWord(w, str(d[w].value), v.span)
        cmp_ops = {"lt": "<", "le": "<=", "gt": ">", "ge": ">=", "eq": "=="}
        qty = {k: x for k, x in d.items() if k not in cmp_ops and k != "range"}
        if len(qty) != 1:
            _fail(
                "yaml-guard",
                "a comparison names one quantity and `lt`, `le`, `gt`, `ge`, `eq` or `range`",
                v.span,
            )
        lhs = self.quantity(
            LV(qty, v.span) if list(qty)[0] != "time_in_phase" else LV("time_in_phase", v.span)
        )
        for k, op in cmp_ops.items():
            if k in d:
                return A.GCmp(lhs, op, _num(d[k]), v.span)
        if "range" in d:
            r = d["range"]
            if not r.is_list or len(r.value) != 2:
                _fail("bad-range", "range is [lo, hi]", r.span)
            return A.GRange(lhs, A.Vec(tuple(_num(x) for x in r.value), None, r.span), v.span)
        _fail("yaml-guard", "a comparison needs `lt`, `le`, `gt`, `ge`, `eq` or `range`", v.span)

    # ------------------------------------------------------------------ controller
    def controller(self, v: LV) -> list[A.Stmt]:
        if not v.is_map:
            _fail("yaml-type", "controller is a mapping", v.span)
        out: list[A.Stmt] = []
        known = {
            "stiffness",
            "damping",
            "safety_force",
            "hand",
            "elbow",
            "follow",
            "nullspace_stiffness",
        }
        for k, x in v.value.items():
            if k not in known:
                _fail(
                    "yaml-key",
                    f"unknown controller setting `{k}`",
                    v.key_span(k),
                    did_you_mean(k, known) or "settings: " + ", ".join(sorted(known)),
                )
            if k == "stiffness":
                if not x.is_map:
                    _fail("yaml-type", "stiffness is {translation: N/m, rotation: N*m/rad}", x.span)
                items = tuple(
                    (n, _num(s, "N/m" if n in ("translation", "x", "y", "z") else "N*m/rad"))
                    for n, s in x.value.items()
                )
                out.append(A.StiffnessStmt(items, x.span))
            elif k == "nullspace_stiffness":
                out.append(A.StiffnessStmt((("nullspace", _num(x, "N*m/rad")),), x.span))
            elif k == "damping":
                out.append(A.DampingStmt(_num(x), x.span))
            elif k == "safety_force":
                out.append(A.SafetyStmt(_num(x, "N"), x.span))
            elif k == "elbow":
                if not x.is_list:
                    _fail("bad-vector", "elbow is a list of 7 joint angles [rad]", x.span)
                out.append(
                    A.ElbowStmt(A.Vec(tuple(_num(q) for q in x.value), "rad", x.span), None, x.span)
                )
            elif k == "follow":
                lo, hi = self._need(x, "lo"), self._need(x, "hi")
                hold = bool(x.get("hold_heading", LV(False, x.span)).value)
                out.append(
                    A.FollowStmt(
                        A.Vec(tuple(_num(q) for q in lo.value), "m", lo.span),
                        A.Vec(tuple(_num(q) for q in hi.value), "m", hi.span),
                        hold,
                        x.span,
                    )
                )
            elif k == "hand":
                if isinstance(x.value, str):
                    out.append(A.HandStmt(x.value, None, None, x.span))
                    continue
                cfg = x.get("configuration")
                stiff = x.get("stiffness")
                grasp = x.get("grasp")
                if cfg is not None:
                    out.append(
                        A.HandStmt(
                            str(cfg.value),
                            str(grasp.value) if grasp is not None else None,
                            _num(stiff, "N*m/rad") if stiff is not None else None,
                            x.span,
                        )
                    )
                joints = x.get("joints")
                for jn, jv in joints.value.items() if joints is not None and joints.is_map else []:
                    out.append(A.HandStmt("custom", None, None, jv.span, str(jn), _num(jv, "rad")))
        return out

    # ------------------------------------------------------------------ skills
    def _need(self, v: LV, key: str) -> LV:
        x = v.get(key) if v.is_map else None
        if x is None:
            _fail("yaml-missing", f"`{key}` is missing", v.span)
        return x

    def _note_role(self, ref: A.Ref) -> None:
        head = ref.parts[0]
        if self.listing and head not in BUILTIN and head not in self.roles:
            self.roles[head] = (head, True)
