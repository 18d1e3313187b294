"""The skill AST -> sctc's whole-skill YAML (docs/yaml.md).

Mappings and simple constraints are written in the paper's form (``frame``, ``mapping``,
``scaling``, ``auxiliary_functions``); anything the paper's form cannot say is written as
a ``.sct`` statement string, which the importer parses back. Order is kept, so the lowered
IR is the same.
"""

from __future__ import annotations

import yaml

from sctc.errors import SctcError
from sctc.frontend import fmt
from sctc.frontend.parse import ast as A
from sctc.ir import DOFS
from sctc.ir import units as U


class ExportError(SctcError, ValueError):
    pass


def _si(e: A.Expr, default_unit: str | None = None) -> float | str:
    """A constant in SI units, or the expression's text when it is not a plain number.

    ``default_unit`` is the unit written after a list, for items that have none.
    """
    neg = 1.0
    if isinstance(e, A.UnOp) and isinstance(e.arg, (A.Num, A.Ref)):
        neg, e = (-1.0 if e.op == "-" else 1.0), e.arg
    if isinstance(e, A.Ref) and e.parts == ("inf",):
        return "-inf" if neg < 0 else "inf"
    if isinstance(e, A.Num):
        unit = e.unit or default_unit
        scale = U.parse_unit(unit)[0] if unit else 1.0
        v = neg * e.value * scale
        return int(v) if v == int(v) and abs(v) < 1e15 else v
    return fmt.expr(e if neg > 0 else A.UnOp("-", e, e.span))


def _frame_list(ref: A.Ref, n: int) -> list[str]:
    return list(ref.parts[:n])


def _channel_name(e: A.Expr) -> str | None:
    if isinstance(e, A.Ref) and len(e.parts) == 1 and e.parts[0].startswith("x"):
        return "x_" + e.parts[0][1:] if e.parts[0][1:].isdigit() else e.parts[0]
    if isinstance(e, A.UnOp) and e.op == "-":
        inner = _channel_name(e.arg)
        return "-" + inner if inner else None
    return None


def _mapping_entry(s: A.MapStmt, aux_index: int) -> dict | None:
    """A paper-form mapping entry for one map statement, or None if it has no such form."""
    if len(s.target.parts) < 2:
        return None
    frame, dof = s.target.parts[:-1], s.target.parts[-1]
    if dof not in DOFS or len(frame) > 2:
        return None
    scale = _si(s.scale) if s.scale is not None else 1
    if not isinstance(scale, (int, float)):
        return None
    i = DOFS.index(dof)
    mapping: list = [0] * 6
    scaling: list = [0] * 6
    scaling[i] = scale
    entry: dict = {"frame": list(frame)}
    ch = _channel_name(s.source)
    if ch is not None:
        mapping[i] = ch
    elif isinstance(s.source, A.Call) and s.source.name == "normalized_scalar":
        c = s.source
        chans = [a.value for a in c.args if a.key is None]
        kw = {a.key: a.value for a in c.args if a.key}
        if "in" in kw or not all(_channel_name(x) for x in chans) or "along" not in kw:
            return None
        along = kw["along"]
        if not isinstance(along, A.Ref) or len(along.parts) != 3:
            return None
        k = kw.get("scale")
        ks: list = [1] * len(chans)
        if isinstance(k, A.Vec):
            ks = [_si(x) for x in k.items]
        elif k is not None:
            ks = [_si(k)] * len(chans)
        if not all(isinstance(x, (int, float)) for x in ks):
            return None
        name = f"aux_{aux_index}"
        mapping[i] = name
        amap: list = [0] * 6
        ascale: list = [0] * 6
        for j, (chx, kk) in enumerate(zip(chans, ks)):
            amap[j] = _channel_name(chx)
            ascale[j] = kk
        entry["auxiliary_functions"] = {
            name: {
                "function": "normalized_scalar",
                "target_frame": [along.parts[0], along.parts[1], along.parts[2].upper()],
                "mapping": amap,
                "scaling": ascale,
            }
        }
    else:
        return None
    entry["mapping"] = mapping
    entry["scaling"] = scaling
    return entry


def _constraint_entry(s: A.ConstrainStmt) -> dict | str:
    """Paper form for `F.dof in [lo, hi]` / `F.dof = v`; otherwise a .sct string."""
    text = fmt.stmt(s)[len("constrain ") :]
    lhs = s.lhs
    if not (
        isinstance(lhs, A.Ref)
        and len(lhs.parts) >= 2
        and lhs.parts[-1] in DOFS
        and len(lhs.parts) <= 3
        and s.softness is None
    ):
        return text
    frame, dof = list(lhs.parts[:-1]), lhs.parts[-1]
    i = DOFS.index(dof)
    mapping: list = ["x"] * 6
    ref = _frame_list(s.relative_to, 2) if s.relative_to is not None else frame
    if s.relation == "in" and isinstance(s.rhs, A.Vec) and not s.rhs.unit:
        lo, hi = (_si(x) for x in s.rhs.items)
        if not all(isinstance(x, (int, float)) or x in ("inf", "-inf") for x in (lo, hi)):
            return text
        scaling = [0] * 6
        scaling[i] = 1
        mapping[i] = "range_limit"
        return {
            "frame": frame,
            "mapping": mapping,
            "auxiliary_functions": {
                "range_limit": {
                    "function": "stay_within_range",
                    "reference": ref,
                    "scaling": scaling,
                    "range": [lo, hi],
                }
            },
        }
    if s.relation in ("=", "==") and s.relative_to is None:
        v = _si(s.rhs)
        if isinstance(v, (int, float)):
            mapping[i] = v
            return {"frame": frame, "mapping": mapping}
    return text


def _controller(stmts: list[A.Stmt]) -> dict:
    out: dict = {}
    for s in stmts:
        if isinstance(s, A.StiffnessStmt):
            for k, v in s.items:
                if k == "nullspace":
                    out["nullspace_stiffness"] = _si(v)
                else:
                    out.setdefault("stiffness", {})[k] = _si(v)
        elif isinstance(s, A.DampingStmt):
            out["damping"] = _si(s.ratio)
        elif isinstance(s, A.SafetyStmt):
            out["safety_force"] = _si(s.force)
        elif isinstance(s, A.ElbowStmt):
            out["elbow"] = [_si(x, s.joints.unit) for x in s.joints.items]
            if s.stiffness is not None:
                out["nullspace_stiffness"] = _si(s.stiffness)
        elif isinstance(s, A.FollowStmt):

            def vec(v: A.Expr) -> list:
                assert isinstance(v, A.Vec)
                return [_si(x, v.unit) for x in v.items]

            out["follow"] = {"lo": vec(s.lo), "hi": vec(s.hi), "hold_heading": s.hold_heading}
        elif isinstance(s, A.HandStmt):
            hand = out.setdefault("hand", {})
            if s.joint is not None:
                hand.setdefault("joints", {})[s.joint] = _si(s.value)  # type: ignore[arg-type]
            else:
                hand["configuration"] = s.configuration
                if s.grasp:
                    hand["grasp"] = s.grasp
                if s.stiffness is not None:
                    hand["stiffness"] = _si(s.stiffness)
    return out


def _phase(p: A.PhaseDef) -> dict:
    d: dict = {"name": p.name}
    if p.initial:
        d["initial"] = True
    if p.terminal:
        d["terminal"] = p.terminal
    if p.extends:
        d["extends"] = p.extends
    maps = [s for s in p.body if isinstance(s, A.MapStmt)]
    if maps:
        entries = [_mapping_entry(s, i) for i, s in enumerate(maps)]
        if all(e is not None for e in entries):
            d["input_mapping"] = entries
        else:
            d["input_mapping"] = [fmt.stmt(s)[len("map ") :] for s in maps]
    autos = [s for s in p.body if isinstance(s, A.AutoStmt)]
    for a in autos:
        d["auto"] = {
            "frame": list(a.target.parts[:-1]),
            "dof": a.target.parts[-1],
            "by": _si(a.by),
            "within": _si(a.within),
        }
    for ad in (s for s in p.body if isinstance(s, A.AutoDriveStmt)):
        d["auto_drive"] = {"to": list(ad.target.parts), "within": _si(ad.within)}
    cons = []
    for s in p.body:
        if isinstance(s, A.ConstrainStmt):
            cons.append(_constraint_entry(s))
        elif isinstance(s, A.UseStmt):
            cons.append(fmt.stmt(s))
    if cons:
        d["active_constraints"] = cons
    ctrl = _controller([s for s in p.body if isinstance(s, A.CONTROLLER_STMTS)])
    if ctrl:
        d["controller"] = ctrl
    trans = []
    for s in p.body:
        if isinstance(s, A.TransitionStmt):
            t: dict = {"to": s.target}
            if s.outcome:
                t["outcome"] = s.outcome
            if s.guard is not None:
                t["when"] = fmt.guard(s.guard)
            trans.append(t)
    if trans:
        d["transitions"] = trans
    return d


def to_dict(m: A.Module) -> dict:
    if m.blocks:
        raise ExportError(
            "blocks defined in the skill file cannot be written as YAML; move "
            "them to a library file and import it"
        )
    if len(m.skills) != 1:
        raise ExportError("a YAML skill file holds exactly one skill")
    sk = m.skills[0]
    d: dict = {"skill": sk.name}
    if m.imports:
        d["imports"] = [i.path for i in m.imports]
    if sk.params:
        d["parameters"] = {
            p.name: ({"class": p.cls, "in_hand": True} if p.in_hand else p.cls) for p in sk.params
        }
    if sk.interface is not None:
        d["interface"] = list(sk.interface.names)
    if sk.rates is not None:
        d["rates"] = {"linear": _si(sk.rates.linear), "angular": _si(sk.rates.angular)}
    if sk.frames:
        frames = {}
        for f in sk.frames:
            fd: dict = {"frame": list(f.base.parts)}
            if f.facing is not None:
                fd["facing"] = list(f.facing.parts)
                if f.facing_from is not None:
                    fd["facing_from"] = list(f.facing_from.parts)
            if f.offset is not None:
                fd["offset"] = [_si(x, f.offset.unit) for x in f.offset.items]
            if f.rotated is not None:
                fd["rotated"] = [_si(x, f.rotated.unit) for x in f.rotated.items]
            frames[f.name] = fd
        d["frames"] = frames
    ctrl = _controller(list(sk.defaults))
    if ctrl:
        d["controller"] = ctrl
    d["states"] = [_phase(p) for p in sk.phases]
    return d


class _Dumper(yaml.SafeDumper):
    pass


def _flow_lists(dumper: yaml.SafeDumper, data: list):
    flow = all(not isinstance(x, (dict, list)) for x in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


_Dumper.add_representer(list, _flow_lists)


def to_yaml(m: A.Module) -> str:
    return yaml.dump(to_dict(m), Dumper=_Dumper, sort_keys=False, width=100)
