"""What the Foxglove layout's plotted paths resolve to in decoded messages (shared by the bag and live tests)."""

import re


def plotted_value(first: dict[str, object], path: str) -> object:
    """The value at a plotted ``path`` (``/topic.field[i].field``) in ``first[topic]``, a decoded message of that topic."""
    topic, _, fields = path.partition(".")
    assert topic in first, path
    value = first[topic]
    for part in fields.split("."):
        name, idx = re.fullmatch(r"(\w+)(?:\[(\d+)\])?", part).groups()
        value = getattr(value, name)
        if idx is not None:
            value = value[int(idx)]
    return value
