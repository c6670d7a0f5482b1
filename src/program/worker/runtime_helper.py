# Worker-private helpers of the program runtime (never shown to models). Executed once in a
# private namespace before lockdown; the C++ worker calls these functions.
import copy
import linecache
import traceback
import typing


class Invalid(Exception):
    """A program that does not have the required shape (kind "invalid" or "bad_return")."""

    def __init__(self, kind, message):
        super().__init__(message)
        self.kind = kind


def register_source(filename, text):
    linecache.cache[filename] = (len(text), None, text.splitlines(True), filename)


_KEPT = ("<program>", "<api>")
_MAX_TRACEBACK = 8000


def format_exception(exc, tb=None):
    """(message, traceback text, line in <program> or 0); frames outside the program and the API
    are dropped."""
    tb = tb if tb is not None else exc.__traceback__
    frames = [f for f in traceback.extract_tb(tb) if f.filename in _KEPT]
    only = "".join(traceback.format_exception_only(type(exc), exc))
    text = ""
    if frames:
        text = "Traceback (most recent call last):\n"
        text += "".join(traceback.StackSummary.from_list(frames).format())
    text += only
    if len(text) > _MAX_TRACEBACK:
        half = _MAX_TRACEBACK // 2
        text = text[:half] + "\n[... traceback shortened ...]\n" + text[-half:]
    line = 0
    if isinstance(exc, SyntaxError) and exc.filename == "<program>":
        line = exc.lineno or 0
    else:
        for f in frames:
            if f.filename == "<program>":
                line = f.lineno or 0
    message = only.strip().splitlines()[-1] if only.strip() else type(exc).__name__
    return _utf8(message), _utf8(text), line


def _utf8(text):
    """`text` with lone surrogates (not encodable as UTF-8) written as \\udXXX escapes."""
    return text.encode("utf-8", "backslashreplace").decode("utf-8")


_CONTAINERS = (list, dict, set, bytearray)
_ABSENT = object()


def snapshot_state(ns):
    """The module state every gen_plan call starts from: the namespace's bindings, and deep
    copies of its plain containers (lists, dicts, sets, bytearrays, numpy arrays)."""
    import numpy
    saved = dict(ns)
    copies = {}
    for name, value in saved.items():
        if type(value) in _CONTAINERS or type(value) is numpy.ndarray:
            try:
                copies[name] = copy.deepcopy(value)
            except Exception:
                pass
    return saved, copies


def _same(a, b):
    import numpy
    try:
        if type(a) is numpy.ndarray:
            return a.shape == b.shape and a.dtype == b.dtype and bool(numpy.array_equal(a, b))
        return bool(a == b)
    except Exception:
        return False


def restore_state(ns, snap):
    """Puts the module state back as it was after loading, so that no call sees what an earlier
    call did (results must not depend on which worker ran which sample); returns the names
    that gen_plan had changed."""
    saved, copies = snap
    changed = []
    for name in set(ns) | set(saved):
        if ns.get(name, _ABSENT) is not saved.get(name, _ABSENT):
            changed.append(name)
    if changed:
        ns.clear()
        ns.update(saved)
    for name, kept in copies.items():
        value = saved[name]
        if _same(value, kept):
            continue
        changed.append(name)
        try:
            fresh = copy.deepcopy(kept)
            if isinstance(value, (list, bytearray)):
                value[:] = fresh
            elif isinstance(value, (dict, set)):
                value.clear()
                value.update(fresh)
            else:
                value[...] = fresh
        except Exception:
            ns[name] = copy.deepcopy(kept)
    return sorted(set(changed))


def _is_collection_annotation(annotation):
    if annotation in (list, dict, tuple, set):
        return True
    origin = typing.get_origin(annotation)
    if origin in (list, dict, tuple, set):
        return True
    if isinstance(annotation, str):
        head = annotation.strip().split("[")[0].strip().lower()
        return head in ("list", "dict", "tuple", "set", "typing.list", "typing.dict")
    return False


def parameter_names(ns):
    """gen_plan's parameters after the first, after checking both functions' shapes."""
    for name in ("gen_plan", "gen_domain"):
        if name not in ns:
            raise Invalid("invalid", f"the program does not define {name}()")
        if not callable(ns[name]) or not hasattr(ns[name], "__code__"):
            raise Invalid("invalid", f"{name} must be a function defined with def")
    code = ns["gen_plan"].__code__
    if code.co_flags & 0x04 or code.co_flags & 0x08:
        raise Invalid("invalid", "gen_plan must not take *args or **kwargs; name every parameter")
    if code.co_kwonlyargcount:
        raise Invalid("invalid", "gen_plan must not have keyword-only parameters")
    names = list(code.co_varnames[: code.co_argcount])
    if not names:
        raise Invalid("invalid", "gen_plan must take the initial state as its first parameter")
    annotations = getattr(ns["gen_plan"], "__annotations__", {}) or {}
    for n in names[1:]:
        if n in annotations and _is_collection_annotation(annotations[n]):
            raise Invalid("invalid", f"gen_plan parameter '{n}' is annotated as a list or dict; "
                          "parameters after `initial` must be numbers or strings")
    dcode = ns["gen_domain"].__code__
    if dcode.co_argcount < 1 and not dcode.co_flags & 0x04:
        raise Invalid("invalid", "gen_domain must take the initial state as its only parameter")
    return names[1:]


def describe_domain(domain, names):
    """[(name, description dict)] in gen_plan's order, after checking the keys."""
    if not isinstance(domain, dict):
        raise Invalid("bad_return", f"gen_domain returned {type(domain).__name__}; expected a "
                      "dict mapping each gen_plan parameter name to a sampler")
    keys = list(domain.keys())
    for k in keys:
        if not isinstance(k, str):
            raise Invalid("bad_return", f"gen_domain key {k!r} is not a string")
    missing = [n for n in names if n not in domain]
    extra = [k for k in keys if k not in names]
    if missing or extra:
        parts = []
        if missing:
            parts.append("no sampler for " + ", ".join(missing))
        if extra:
            parts.append("samplers for parameters gen_plan does not take: " + ", ".join(extra))
        raise Invalid("invalid", "gen_domain keys must equal gen_plan's parameters after "
                      f"`initial` ({', '.join(names) or 'none'}): " + "; ".join(parts))
    out = []
    for n in names:
        sampler = domain[n]
        describe = getattr(type(sampler), "_ifl_describe", None)
        if describe is None:
            raise Invalid("bad_return", f"gen_domain()['{n}'] is {type(sampler).__name__}, not a "
                          "sampler (ContinuousSampler, DiscreteSampler, ...)")
        out.append((n, describe(sampler)))
    return out
