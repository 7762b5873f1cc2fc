"""Option choices shared by the command's sub-apps (the names of workers.vision.methods.METHODS
and workers.localisers.LOCALISERS, which import the vision stack: too slow for `--help`)."""

from __future__ import annotations

from enum import Enum


class Method(str, Enum):
    default = "default"
    paper = "paper"


class Localiser(str, Enum):
    detector = "detector"
    classical = "classical"
