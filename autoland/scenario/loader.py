"""Read a scenario file into a ``Scenario``; every error names file, line and key.

``extends``: a scenario may start from a base file, ``extends: base.yaml`` (a path,
absolute or relative to the file that says it: users extend the shipped scenarios from
their own folders), and override its keys: mappings merge key by key (recursively),
anything else the child gives (a value, a list, ``null``) replaces the base's. A base may
extend another; a cycle is an error. Every key keeps the file and line it came from, so an
error in a key that the base set names the base file and line. The merged scenario is then
validated as one file.

The design of record: a JSBSim scenario of the project's aircraft with no ``autopilot``,
or with a partial one (no ``glide`` section: say, only ``lateral``), flies its aircraft's
design of record (:data:`DEFAULT_AUTOPILOTS`), the scenario's own autopilot keys merged
over it, and takes the design's ``guidance`` and ``sim`` where it gives none.
"""

from __future__ import annotations

import difflib
import os
import typing
from pathlib import Path

from pydantic import BaseModel, ValidationError

from autoland.errors import ScenarioError
from autoland.fsutil import NotReadable, describe_os_error, read_regular
from autoland.scenario.model import Scenario
from autoland.scenario.yamlsrc import MAX_FILE_BYTES, load_yaml

PROJECT_DIR = Path(__file__).resolve().parents[2]
MAX_EXTENDS_DEPTH = 32


def _line_for(loc: tuple, lines: dict, path: str) -> tuple[str, int | None]:
    """The file and line of the nearest key of ``loc`` that the map knows; the map's
    values are lines of ``path`` or ``(file, line)`` pairs."""
    for n in range(len(loc), -1, -1):
        if loc[:n] in lines:
            where = lines[loc[:n]]
            return where if isinstance(where, tuple) else (path, where)
    return path, None


# units by key suffix, for the bound in a message
_UNITS = (("_fps", "ft/s"), ("_rps", "rad/s"), ("_deg_s", "deg/s"), ("_dps", "deg/s"),
          ("_ft", "ft"), ("_rad", "rad"), ("_deg", "deg"), ("_kt", "kt"), ("_s", "s"))
_BOUNDS = {"greater_than_equal": ("ge", "greater than or equal to"),
           "greater_than": ("gt", "greater than"),
           "less_than_equal": ("le", "less than or equal to"), "less_than": ("lt", "less than")}
MAX_SHOWN_CHARS = 80


def shown_value(value) -> str:
    """A value as a message shows it: its repr, at most ``MAX_SHOWN_CHARS`` characters."""
    if isinstance(value, float):
        text = f"{value:g}"
    else:
        try:
            text = repr(value)
        except ValueError:                      # an int too long to print
            text = f"an integer of more than {MAX_SHOWN_CHARS} digits"
    return text if len(text) <= MAX_SHOWN_CHARS else text[:MAX_SHOWN_CHARS - 3] + "..."


def _unit(loc) -> str:
    last = str(loc[-1]) if loc else ""
    return next((f" {u}" for suffix, u in _UNITS if last.endswith(suffix)), "")


def describe_error(err: dict) -> str:
    """A pydantic error as one line: what is wrong, the bound it breaks, what was found."""
    msg = err["msg"]
    kind = err["type"]
    if kind == "extra_forbidden":
        return "unknown key"
    if kind == "union_tag_invalid":
        ctx = err.get("ctx", {})
        return (f"unknown kind {shown_value(ctx.get('tag'))}; expected one of "
                f"{ctx.get('expected_tags')}")
    if kind == "union_tag_not_found":
        return "a kind is required (linear or jsbsim)"
    if kind == "missing":
        return "required key is missing"
    bound = (err.get("ctx") or {}).get(_BOUNDS.get(kind, ("", ""))[0])
    if isinstance(bound, int | float):      # the bound as %g, with the key's unit
        return (f"Input should be {_BOUNDS[kind][1]} {bound:g}{_unit(err.get('loc', ()))}; "
                f"found {shown_value(err.get('input'))}")
    if "input" in err and kind not in ("value_error",):
        return f"{msg}; found {shown_value(err['input'])}"
    return msg.removeprefix("Value error, ")


_describe = describe_error


def _data_path(loc, data) -> tuple:
    """``loc`` without the union tags pydantic inserts (``plant.linear.x`` is ``plant.x``
    in the file): keep the parts that index the data."""
    out, node = [], data
    for part in loc:
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
        elif isinstance(node, dict) and part == node.get("kind"):
            continue
        else:
            node = None
        out.append(part)
    return tuple(out)


def parse_scenario(data, lines: dict, path: str) -> Scenario:
    """Validate plain ``data`` into a ``Scenario``; raise ``ScenarioError`` at the first error.

    ``lines`` maps a key path (tuple of keys and indices) to its line in ``path``, or to a
    ``(file, line)`` pair for keys that came from another file (a base)."""
    if not isinstance(data, dict):
        raise ScenarioError(
            f"a scenario is a mapping of keys, found {type(data).__name__}", path, 1
        )
    try:
        return Scenario.model_validate(data)
    except ValidationError as exc:
        found = [_located(err, data, lines, path) for err in exc.errors()]
    unique = list(dict.fromkeys(found))
    unique.sort(key=lambda e: (e[0] != path, e[0], e[1] if e[1] is not None else 10**9))
    errors = [ScenarioError(message, file, line, key) for file, line, key, message in unique]
    raise ScenarioError(errors[0].detail, errors[0].path, errors[0].line, errors[0].key,
                        errors[1:]) from None


def _located(err: dict, data, lines: dict, path: str) -> tuple:
    """(file, line, key, message) of one pydantic error."""
    loc = _data_path(err["loc"], data)
    if err["type"] in ("union_tag_invalid", "union_tag_not_found"):
        loc = (*loc, "kind")
    key = ".".join(str(k) for k in loc) or None
    message = _describe(err)
    if err["type"] == "extra_forbidden" and loc:
        near = difflib.get_close_matches(str(loc[-1]), known_keys(loc[:-1], data), n=1)
        if near:
            message += f" (did you mean {near[0]!r}?)"
    file, line = _line_for(loc, lines, path)
    if file != path:
        message += f" (set in the base of {path})"
    return file, line, key, message


def _model_in(annotation, value):
    """The pydantic model class ``annotation`` holds for ``value`` (a tagged union by the
    value's ``kind``), or None."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    models = [a for a in _flatten(annotation) if isinstance(a, type) and issubclass(a, BaseModel)]
    if len(models) > 1 and isinstance(value, dict):
        for m in models:
            kind = m.model_fields.get("kind")
            if kind is not None and value.get("kind") in typing.get_args(kind.annotation):
                return m
    return models[0] if len(models) == 1 else None


def _flatten(annotation) -> list:
    out = []
    for a in typing.get_args(annotation) or ():
        out += [a] if isinstance(a, type) else _flatten(a)
    return out


def _item_type(annotation):
    """The item type of a ``list[X]`` (also inside an Optional), or None."""
    if typing.get_origin(annotation) is list:
        return typing.get_args(annotation)[0]
    for a in typing.get_args(annotation) or ():
        item = _item_type(a)
        if item is not None:
            return item
    return None


def known_keys(loc: tuple, data) -> list[str]:
    """The keys the schema takes at ``loc`` (a path into ``data``), [] if unknown there."""
    annotation, node = Scenario, data
    for part in loc:
        model = _model_in(annotation, node)
        if isinstance(part, str) and model is not None and part in model.model_fields:
            annotation = model.model_fields[part].annotation
            node = node.get(part) if isinstance(node, dict) else None
        elif isinstance(part, int) and _item_type(annotation) is not None:
            annotation = _item_type(annotation)
            node = node[part] if isinstance(node, list) and 0 <= part < len(node) else None
        else:
            return []
    model = _model_in(annotation, node)
    return list(model.model_fields) if model is not None else []


def read_scenario_text(p, shown: str | None = None) -> str:
    """The text of scenario file ``p``: a regular file of at most ``MAX_FILE_BYTES``, UTF-8;
    a ``ScenarioError`` naming ``shown`` (default ``p``) otherwise, before reading a FIFO,
    a device or a folder."""
    shown = str(p) if shown is None else shown
    try:
        data = read_regular(Path(p), MAX_FILE_BYTES)
    except FileNotFoundError:
        raise ScenarioError("no such file", shown) from None
    except NotReadable as exc:
        raise ScenarioError(str(exc), shown) from None
    except OSError as exc:
        raise ScenarioError(f"cannot read: {describe_os_error(exc)}", shown) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"not UTF-8 text (byte {exc.start:,}: {exc.reason})", shown) \
            from None
    return text


def _read(p: Path, shown: str) -> str:
    return read_scenario_text(p, shown)


def deep_merge(base, child, at: tuple = (), replaced: set | None = None):
    """``child`` over ``base``: mappings merge key by key, anything else replaces.
    Adds to ``replaced`` every key path where the child's value replaced the base's."""
    if not (isinstance(base, dict) and isinstance(child, dict)):
        if replaced is not None:
            replaced.add(at)
        return child
    out = dict(base)
    for k, v in child.items():
        if k in base:
            out[k] = deep_merge(base[k], v, (*at, k), replaced)
        else:
            out[k] = v
    return out


def _load_tree(shown: str, real: Path, chain: tuple[Path, ...]):
    """Data and ``key path -> (file, line)`` of the file ``real`` with its bases merged in."""
    data, lines = load_yaml(_read(real, shown), shown)
    where = {k: (shown, v) for k, v in lines.items()}
    if not isinstance(data, dict) or "extends" not in data:
        return data, where
    ext = data.pop("extends")
    line = lines.get(("extends",))
    where.pop(("extends",), None)

    def fail(message: str):
        return ScenarioError(message, shown, line, "extends")

    if not isinstance(ext, str) or not ext.strip():
        raise fail(f"the path of a base scenario file is expected, found {ext!r}")
    base_real = (real.parent / os.path.expanduser(ext)).resolve()
    base_shown = os.path.normpath(os.path.join(os.path.dirname(shown), ext))
    if base_real == real or base_real in chain:
        names = [str(p) for p in (*chain, real, base_real)]
        start = names.index(str(base_real))
        raise fail("extends cycle: " + " -> ".join(names[start:]))
    if len(chain) >= MAX_EXTENDS_DEPTH:
        raise fail(f"more than {MAX_EXTENDS_DEPTH} bases in a row")
    if not base_real.exists():
        raise fail(f"no base file {ext!r} (looked for {base_real})")
    if not base_real.is_file():
        raise fail(f"base {ext!r} ({base_real}) is not a regular file")
    base, base_where = _load_tree(base_shown, base_real, (*chain, real))
    if not isinstance(base, dict):
        raise ScenarioError(f"a base scenario is a mapping of keys, found {type(base).__name__}",
                            base_shown, 1)
    replaced: set[tuple] = set()
    merged = deep_merge(base, data, (), replaced)
    kept = {k: v for k, v in base_where.items()
            if k and not any(k[:len(r)] == r for r in replaced)}
    kept.update(where)
    return merged, kept


# The design of record each aircraft flies when a scenario gives no ``autopilot``: the
# autopilot section of these project scenarios (found from the project folder).
DEFAULT_AUTOPILOTS = {
    ("linear", None): "scenarios/paper/glide_linear.yaml",
    ("jsbsim", "transport"): "scenarios/transport/autoland_jsbsim.yaml",
    ("jsbsim", "f16"): "scenarios/f16/landing_jsbsim.yaml",
}


# what a scenario without an autopilot takes from its aircraft's design of record (each
# only if the scenario does not give it): the controllers, the flare and rollout they were
# tuned with, and a duration long enough to land
DESIGN_SECTIONS = ("autopilot", "guidance", "sim")


def default_autopilot_file(data) -> Path | None:
    """The project scenario whose autopilot a scenario without one flies (None: no default
    for its plant: a stock JSBSim aircraft, or no plant given)."""
    plant = data.get("plant") if isinstance(data, dict) else None
    if not isinstance(plant, dict) or plant.get("stock") or plant.get("aircraft_dir"):
        return None
    kind = plant.get("kind")
    key = (kind, None) if kind == "linear" else (kind, plant.get("aircraft"))
    rel = DEFAULT_AUTOPILOTS.get(key)
    return None if rel is None else PROJECT_DIR / rel


def _resolve_aircraft_dir(data, where: dict) -> None:
    """``plant.aircraft_dir`` made absolute, relative to the file that names it."""
    plant = data.get("plant") if isinstance(data, dict) else None
    folder = plant.get("aircraft_dir") if isinstance(plant, dict) else None
    if not isinstance(folder, str) or not folder.strip():
        return
    named_in = where.get(("plant", "aircraft_dir"))
    base = Path(named_in[0]).parent if isinstance(named_in, tuple) else Path(".")
    plant["aircraft_dir"] = str((base / os.path.expanduser(folder)).resolve())


def _with_design_of_record(data: dict, where: dict, p: Path) -> tuple[dict, dict]:
    """``data`` with its aircraft's design of record merged in where it gives no autopilot
    or a partial one (no ``glide``): the design's autopilot under the scenario's own keys,
    and its guidance and sim where the scenario gives none."""
    ap = data.get("autopilot")
    partial = isinstance(ap, dict) and "glide" not in ap
    if "autopilot" in data and not partial:
        return data, where
    ref = default_autopilot_file(data)
    if ref is None or not ref.is_file() or ref.resolve() == p.resolve():
        return data, where
    ref_data, ref_where = _load_tree(str(ref), ref.resolve(), ())
    taken = [k for k in DESIGN_SECTIONS if k not in data and k in ref_data]
    out = {**data, **{k: ref_data[k] for k in taken}}

    def from_ref(k) -> tuple:
        v = ref_where[k]
        return v if isinstance(v, tuple) else (str(ref), v)

    out_where = {**where, **{k: from_ref(k) for k in ref_where if k[:1] in {(t,) for t in taken}}}
    if partial and isinstance(ref_data.get("autopilot"), dict):
        replaced: set[tuple] = set()
        out["autopilot"] = deep_merge(ref_data["autopilot"], ap, ("autopilot",), replaced)
        for k in ref_where:
            if k[:1] == ("autopilot",) and len(k) > 1 and k not in out_where and not any(
                    k[:len(r)] == r for r in replaced):
                out_where[k] = from_ref(k)
    return out, out_where


def load_tree(path) -> tuple[dict, dict]:
    """The plain data of scenario ``path`` with its bases merged in and, when it has no
    ``autopilot`` or a partial one, its aircraft's design of record
    (:data:`DEFAULT_AUTOPILOTS`: the :data:`DESIGN_SECTIONS` the scenario does not give, the
    design's autopilot under a partial one); ``plant.aircraft_dir`` made absolute; and where
    each key came from (file, line)."""
    p = Path(path)
    if p.is_dir():
        raise ScenarioError("is a folder, not a scenario file", str(p))
    data, where = _load_tree(str(p), p.resolve(), ())
    if isinstance(data, dict):
        data, where = _with_design_of_record(data, where, p)
    _resolve_aircraft_dir(data, where)
    return data, where


def load_scenario(path) -> Scenario:
    """Load and validate the scenario file at ``path`` (its ``extends`` bases merged in;
    without an ``autopilot``, its aircraft's default design)."""
    data, where = load_tree(path)
    return parse_scenario(data, where, str(path))
