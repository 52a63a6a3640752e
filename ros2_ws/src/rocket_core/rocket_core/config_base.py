"""The base of the config schema: strict frozen models and the config error."""
from __future__ import annotations

from pathlib import Path

from pydantic import BaseModel, ConfigDict


class ConfigError(ValueError):
    """A mission file that cannot be flown, with one line per problem."""


def read_text_file(path, error=ConfigError, accepted: str = "a text file") -> str:
    """The UTF-8 text of a data file, or `error` naming the first byte that is not text."""
    path = Path(path)
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"{path}: not a text file (byte 0x{exc.object[exc.start]:02x} at offset {exc.start} is not "
                    f"UTF-8); accepted: {accepted}") from None


class _Strict(BaseModel):
    # allow_inf_nan=False: a NaN or infinite number anywhere in the mission file (a scale factor, a wind table
    # row, a soft-iron entry) is refused by field at load, before a node could fail on it mid-start
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)
