"""Which side of a result is injured and which healthy, and the colour and line key every figure and the
animation share: the injured side red and solid, the healthy side blue and dashed, crutches green, the
trunk grey, contact forces purple. A result without roles (no injured side) keys its sides as right and
left instead."""

from __future__ import annotations

import re

ROLE_COLOURS = {"injured": "tab:red", "healthy": "tab:blue", "crutch": "tab:green", "centre": "0.3"}
ROLE_STYLES = {"injured": "-", "healthy": "--", "crutch": "-", "centre": "-"}
SIDE_COLOURS = {"right": "tab:red", "left": "tab:blue", "centre": "0.3"}
SIDE_STYLES = {"right": "-", "left": "--", "centre": "-"}
FORCE_COLOUR = "tab:purple"


def side_of(name: str) -> str:
    """'right', 'left' or 'centre' from an OpenSim-style name suffix (_r, _l)."""
    if name.endswith("_r"):
        return "right"
    if name.endswith("_l"):
        return "left"
    return "centre"


def base_name(name: str) -> str:
    """The name without its side suffix: hip_flexion_r -> hip_flexion."""
    return re.sub(r"_[rl]$", "", name)


def roles(result) -> dict[str, str]:
    """{'right': 'injured', 'left': 'healthy'} from the result's foot contacts; {} without roles."""
    out = {}
    for c in result.contacts:
        if c.get("kind") == "foot" and c.get("role") in ("injured", "healthy"):
            out[c["side"]] = c["role"]
    return out


class LimbKey:
    """The colour, line style and words of each side of one result."""

    def __init__(self, side_roles: dict[str, str]):
        self.side_roles = dict(side_roles)

    @classmethod
    def of(cls, result) -> LimbKey:
        return cls(roles(result))

    def role(self, side: str) -> str:
        """'injured' / 'healthy' for a side with a role, else the side itself."""
        return self.side_roles.get(side, side)

    def colour(self, side: str) -> str:
        role = self.role(side)
        return ROLE_COLOURS.get(role) or SIDE_COLOURS.get(role, SIDE_COLOURS["centre"])

    def style(self, side: str) -> str:
        role = self.role(side)
        return ROLE_STYLES.get(role) or SIDE_STYLES.get(role, "-")

    def words(self, side: str, noun: str = "") -> str:
        """'injured (right)', 'healthy (left)', 'right' without roles, 'centre'; with a noun 'injured foot
        (right)', 'right foot'."""
        role = self.side_roles.get(side)
        named = f"{role} {noun}".strip() if role else f"{side} {noun}".strip()
        return f"{named} ({side})" if role else named

    def body_colour(self, body: str) -> str:
        """The colour of a body's segment in the stick figure: crutches green, else by side."""
        return ROLE_COLOURS["crutch"] if "crutch" in body else self.colour(side_of(body))

    def sides_by_role(self) -> list[str]:
        """'right' and 'left', the injured one first."""
        return sorted(("right", "left"), key=lambda s: (self.role(s) != "injured", s != "right"))
