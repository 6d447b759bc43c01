"""Where things live: the repository's data, and the build tree that generated files go to.

Nothing generated is ever written into the source tree: figures, recordings and benchmark results go
under ``BUILD``, caches under ``CACHE`` (``BUILD/cache`` unless ``ARTICLE_KIT_CACHE`` names another
folder). :func:`check_folder` is the one check of an output folder a user names (``--out``, the
``out`` argument of the exporters).
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from article_kit.errors import InputError

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "data"
BUILD = Path(os.environ.get("ARTICLE_KIT_BUILD", ROOT / "build"))
CACHE = Path(os.environ.get("ARTICLE_KIT_CACHE", BUILD / "cache"))


def relative(path: Path) -> str:
    """``path`` relative to the repository root when it lies inside it, for messages without absolute paths."""
    path = Path(path).resolve()
    try:
        return path.relative_to(ROOT).as_posix()
    except ValueError:
        return path.name


def _limit(folder: Path, name: str, default: int) -> int:
    try:
        return os.pathconf(folder, name)
    except (OSError, ValueError):
        return default


def _nearest_existing(path: Path) -> Path:
    """The deepest existing path on the way from ``path`` up to the root (``path`` itself if it exists)."""
    for candidate in (path, *path.parents):
        if os.path.lexists(candidate):
            return candidate
    return Path(path.anchor or ".")


def _text(folder: Any, field: str) -> str:
    """The path text of ``folder``: a ``str`` or ``os.PathLike``, not empty, without NUL."""
    if not isinstance(folder, (str, os.PathLike)) or isinstance(folder, bytes):
        raise InputError("expected a folder path (str or pathlib.Path)", field=field, value=folder)
    text = os.fspath(folder)
    if not isinstance(text, str) or not text:
        raise InputError("empty folder name; write '.' for the current folder", field=field, value=text)
    if "\0" in text:
        raise InputError("a path cannot contain a NUL character", field=field, value=text)
    return text


def _check_lengths(path: Path, probe: Path, text: str, field: str) -> None:
    """No name of ``path`` longer than ``NAME_MAX`` and the whole shorter than ``PATH_MAX`` (of ``probe``'s file
    system)."""
    name_max, path_max = _limit(probe, "PC_NAME_MAX", 255), _limit(probe, "PC_PATH_MAX", 4096)
    longest = max((len(os.fsencode(p)) for p in path.parts[1:]), default=0)
    if longest > name_max:
        raise InputError(f"a name in the path is longer than the file system allows ({longest} > {name_max} bytes)",
                         field=field, value=text)
    if len(os.fsencode(path)) >= path_max:
        raise InputError(f"the path is longer than the file system allows ({len(os.fsencode(path))} bytes)",
                         field=field, value=text)


def check_folder(folder: Any, *, field: str = "out", must_exist: bool = False) -> Path:
    """``folder`` as an absolute Path if files can be written (``must_exist``: read) there; else an InputError.

    The design decision: an output folder is checked once, before any work, against everything that
    can be known without writing: a path given as ``str`` or ``os.PathLike`` and not empty (an empty
    string is not taken to mean the current folder; say ``"."``), no NUL byte, no name longer than the
    file system's ``NAME_MAX`` and no path longer than ``PATH_MAX``, nothing on the way that is a file,
    and the nearest existing folder writable by this process (``os.access``; as root that is always
    true, and a read-only file system shows up only when writing: the exporters turn that ``OSError``
    into an InputError naming the file, see :func:`article_kit.files.writing_into`). A folder that
    does not exist yet is fine for writing (it is created) and an error with ``must_exist``.
    """
    text = _text(folder, field)
    path = Path(text).absolute()
    existing = _nearest_existing(path)
    _check_lengths(path, existing if existing.is_dir() else existing.parent, text, field)
    if not existing.is_dir():
        what = "a file, not a folder" if existing.is_file() else "not a folder"
        where = f"is {what}" if existing == path else f"lies under {existing}, which is {what}"
        raise InputError(f"{path} {where}", field=field, value=text)
    if must_exist and existing != path:
        raise InputError(f"no such folder: {path}", field=field, value=text)
    if not must_exist and not os.access(existing, os.W_OK | os.X_OK):
        raise InputError(f"cannot write into {existing}: permission denied", field=field, value=text)
    return path
