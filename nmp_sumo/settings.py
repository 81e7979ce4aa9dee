"""``--set section.key=value``: override any field of a command's configs, and record them.

A command names its configs as *sections* (name -> frozen dataclass instance), for example
``{"sampler": SamplerConfig(), "guard": GuardConfig()}``.  :func:`apply_overrides` applies
``section.key=value`` items to them:

- the text is converted by the field's type: ``bool`` (``true``/``false``/``1``/``0``/``yes``/
  ``no``), ``int``, ``float``, ``str``, ``tuple[float, ...]`` / ``tuple[int, ...]`` /
  ``tuple[str, ...]`` (comma-separated, ``""`` is the empty tuple), and nested dataclasses by
  dotted keys (``train.loss.gamma=5``);
- the new values go through the dataclass again (``dataclasses.replace``), so its
  ``__post_init__`` checks them; its ``ValueError`` becomes a one-line
  :class:`~nmp_sumo.errors.UserError` naming ``section.key`` (exit 2 through the CLI);
- an unknown section or key is a one-line ``UserError`` listing the known ones.

:func:`resolved_config` turns the sections into plain JSON data and :func:`write_config` writes
it atomically as ``config.json`` into an output folder, so every run records what it ran with::

    sections = apply_overrides({"sampler": SamplerConfig(), "eval": EvalConfig()}, args.overrides)
    write_config(out_dir, sections)
"""

from __future__ import annotations

import dataclasses
import json
import typing
from pathlib import Path
from typing import Any

from nmp_sumo import jsonio
from nmp_sumo.errors import UserError
from nmp_sumo.fileio import atomic_write_text

CONFIG_FILE = "config.json"
_TRUE, _FALSE = ("true", "1", "yes"), ("false", "0", "no")


def _fields(obj: Any) -> dict[str, tuple[dataclasses.Field, Any]]:
    """``name -> (field, resolved type)`` of a dataclass instance or class."""
    cls = obj if isinstance(obj, type) else type(obj)
    hints = typing.get_type_hints(cls)
    return {f.name: (f, hints[f.name]) for f in dataclasses.fields(cls)}


def to_text(value: Any) -> str:
    """The ``--set`` text that :func:`convert` reads back as ``value`` (bool, int, float, str or a
    tuple of them)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, tuple):
        return ",".join(to_text(v) for v in value)
    if isinstance(value, float):
        return repr(value)
    return str(value)


def convert(text: str, typ: Any) -> Any:
    """``text`` as a value of type ``typ``; ``ValueError`` when it is not one."""
    if typ is bool:
        low = text.strip().lower()
        if low in _TRUE:
            return True
        if low in _FALSE:
            return False
        raise ValueError
    if typ is int:
        return int(text)
    if typ is float:
        return float(text)
    if typ is str:
        return text
    if typing.get_origin(typ) is tuple:
        args = typing.get_args(typ)
        text = text.strip().strip("()")
        items = [t.strip() for t in text.split(",")] if text.strip() else []
        if items and items[-1] == "" and len(items) > 1:  # "1.0," (a one-element tuple)
            items.pop()
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(convert(t, args[0]) for t in items)
        if len(items) != len(args):
            raise ValueError
        return tuple(convert(t, a) for t, a in zip(items, args))
    raise ValueError(f"a field of type {typ} cannot be set from text")


def _type_name(typ: Any) -> str:
    return typ.__name__ if isinstance(typ, type) else str(typ).replace("typing.", "")


def _keys(obj: Any, prefix: str) -> list[str]:
    """Every settable dotted key of a dataclass instance, nested dataclasses expanded."""
    out = []
    for name, (_, typ) in _fields(obj).items():
        v = getattr(obj, name)
        out += _keys(v, f"{prefix}{name}.") if dataclasses.is_dataclass(v) else [f"{prefix}{name}"]
    return out


def known_keys(sections: dict[str, Any]) -> list[str]:
    """Every ``section.key`` that :func:`apply_overrides` accepts, in field order."""
    return [k for name, obj in sections.items() for k in _keys(obj, f"{name}.")]


def _one_line(msg: str) -> str:
    return " ".join(str(msg).split())


def _parse(obj: Any, prefix: str, path: list[str], text: str, item: str, tree: dict,
           implicit: int = 0) -> None:
    """Convert ``text`` for the field at ``path`` of ``obj`` (reached by the dotted ``prefix``,
    e.g. ``"train.loss."``) and put it into the change ``tree`` (nested dicts for nested
    dataclasses).  Messages spell keys as the user did: without the first ``implicit``
    characters (the default section's ``"train."``)."""
    fields = _fields(obj)
    name, where = path[0], prefix + path[0]
    if name not in fields:
        keys = [k[implicit:] for k in _keys(obj, prefix)]
        raise UserError(f"--set {item}: unknown key {where[implicit:]!r} (known: {', '.join(keys)})")
    _, typ = fields[name]
    current = getattr(obj, name)
    if dataclasses.is_dataclass(current):
        if len(path) == 1:
            raise UserError(f"--set {item}: {where!r} is a section; set one of its keys "
                            f"({', '.join(_keys(current, where + '.'))})")
        _parse(current, where + ".", path[1:], text, item, tree.setdefault(name, {}), implicit)
    elif len(path) > 1:
        raise UserError(f"--set {item}: unknown key {prefix + '.'.join(path)!r} ({where} is a "
                        f"{_type_name(typ)}, not a section)")
    else:
        try:
            tree[name] = convert(text, typ)
        except ValueError:
            raise UserError(f"--set {item}: {text!r} is not a valid {_type_name(typ)} for {where}") from None


def _rebuild(obj: Any, prefix: str, tree: dict, item_of: dict[str, str]) -> Any:
    """``obj`` with the changes of ``tree`` made at once (nested dataclasses first), each
    dataclass re-checked by its ``__post_init__``; its ``ValueError`` names the item that set the
    field it names (all of this dataclass's items when it names none)."""
    changes = {name: (_rebuild(getattr(obj, name), f"{prefix}{name}.", sub, item_of)
                      if isinstance(sub, dict) else sub) for name, sub in tree.items()}
    try:
        return dataclasses.replace(obj, **changes)
    except ValueError as e:
        msg = _one_line(e)
        named = item_of.get(prefix + msg.split(":", 1)[0].strip())
        mine = [it for key, it in item_of.items() if key.startswith(prefix)]
        raise UserError(f"--set {named or ', '.join(mine)}: {msg}") from None


def apply_overrides(sections: dict[str, Any], items: list[str], default_section: str | None = None
                    ) -> dict[str, Any]:
    """``sections`` with every ``section.key=value`` of ``items`` applied (a later item on the
    same key wins); a new dict, the inputs unchanged.  The items of one dataclass are applied
    together, so settings that only make sense together (``trainable=perception_heads`` with
    ``detection_only=true``) can be given in any order.

    With ``default_section``, a key whose first part names no section belongs to that section
    (``lr=1e-4`` is ``train.lr=1e-4`` for ``default_section="train"``).  An unknown section or
    key, a value of the wrong type or one the dataclass refuses: a one-line ``UserError`` naming
    the item."""
    trees: dict[str, dict] = {}
    item_of: dict[str, str] = {}  # "section.key" -> the item that set it
    for item in items:
        if "=" not in item:
            raise UserError(f"--set: expected section.key=value, got {item!r}")
        key, text = item.split("=", 1)
        parts = key.strip().split(".")
        implicit = 0
        if parts[0] not in sections:
            if default_section is None:
                raise UserError(f"--set {item}: unknown section {parts[0]!r} (known sections: "
                                f"{', '.join(sections)})")
            parts, implicit = [default_section, *parts], len(default_section) + 1
        if len(parts) == 1:
            raise UserError(f"--set {item}: {parts[0]!r} is a section; set one of its keys "
                            f"({', '.join(_keys(sections[parts[0]], parts[0] + '.'))})")
        _parse(sections[parts[0]], parts[0] + ".", parts[1:], text, item, trees.setdefault(parts[0], {}),
               implicit)
        item_of[".".join(parts)] = item
    return {name: _rebuild(obj, name + ".", trees[name], item_of) if name in trees else obj
            for name, obj in sections.items()}


def item_key(item: str) -> str:
    """The ``section.key`` of a ``section.key=value`` item (``''`` when it has no ``=``)."""
    return item.split("=", 1)[0].strip() if "=" in item else ""


def _value(sections: dict[str, Any], key: str) -> Any:
    parts = key.split(".")
    v = sections[parts[0]]
    for p in parts[1:]:
        v = getattr(v, p)
    return v


def canonical_items(sections: dict[str, Any], items: list[str]) -> tuple[str, ...]:
    """``items`` as one ``section.key=value`` per key they set, sorted by key, each value the
    text (:func:`to_text`) of its value in ``sections`` (what :func:`apply_overrides` made of
    them): two lists that set the same values give the same tuple (``sim.step_length=0.10`` and
    ``sim.step_length=0.1``; the later of two items on one key).  ``items`` must have been
    applied to ``sections`` (the keys are not checked again)."""
    keys = sorted({item_key(it) for it in items})
    return tuple(f"{k}={to_text(_value(sections, k))}" for k in keys)


def flat_config(config: dict, prefix: str = "") -> dict[str, Any]:
    """``{"section.key": value}`` of a :func:`resolved_config` (nested sections as dotted
    keys)."""
    out: dict[str, Any] = {}
    for k, v in config.items():
        if isinstance(v, dict):
            out.update(flat_config(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def differing_keys(old: dict, new: dict) -> list[tuple[str, Any, Any]]:
    """``(key, old value, new value)`` of every dotted key that the two resolved configs
    (:func:`resolved_config`, or what :func:`read_config` read) both hold with different values,
    in ``new``'s order."""
    a, b = flat_config(old), flat_config(new)
    return [(k, a[k], v) for k, v in b.items() if k in a and a[k] != v]


def _plain(v: Any) -> Any:
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        return {f.name: _plain(getattr(v, f.name)) for f in dataclasses.fields(v)}
    if isinstance(v, (tuple, list)):
        return [_plain(x) for x in v]
    if isinstance(v, Path):
        return str(v)
    return v


def resolved_config(sections: dict[str, Any]) -> dict:
    """``{section: {key: value}}`` of every field, nested dataclasses as nested dicts, tuples
    as lists: what a run used, as JSON data."""
    return {name: _plain(obj) for name, obj in sections.items()}


def write_config(out_dir: str | Path, sections: dict[str, Any]) -> Path:
    """Write :func:`resolved_config` as ``out_dir/config.json`` atomically
    (:func:`nmp_sumo.fileio.atomic_write_text`); returns the path."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / CONFIG_FILE
    text = jsonio.dumps(resolved_config(sections), indent=1) + "\n"
    atomic_write_text(path, text)
    return path


def read_config(path: str | Path) -> dict:
    """The ``config.json`` that :func:`write_config` wrote (a file, or the folder holding it)."""
    path = Path(path)
    return json.loads((path / CONFIG_FILE if path.is_dir() else path).read_text())
