"""Output folders of the ``sarbot`` commands: checked before any work is done, written under a temporary name
and renamed when the work is done, so a failed or interrupted run leaves nothing a later run takes as valid.

- :func:`check_out_dir`: one line naming the flag when the folder is a file, lies under a file, or cannot be
  written in;
- :func:`staged_files`: pictures (a command's few files in a folder that may hold other things): written into
  a hidden staging folder, moved into the folder at the end (same-named files replaced, others kept);
- :func:`replaced_dir`: a dataset (the whole folder is the command's): written into a hidden staging folder
  beside it that takes its place at the end; ``--overwrite`` replaces a previous export there, all of it, and
  nothing else.

Only the standard library: the library modules stay free of the command line.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path


def _existing_ancestor(path: Path) -> Path:
    a = path
    while not (a.exists() or a.is_symlink()):
        if a.parent == a:
            break
        a = a.parent
    return a


def check_out_dir(path: str | Path, flag: str) -> Path:
    """``path`` as a :class:`Path`; ``ValueError`` naming ``flag`` unless it is a folder, or a name a folder
    can be made under, that this process can write in (tried: a probe folder made and removed)."""
    out = Path(path)
    if str(path).strip() == "":
        raise ValueError(f"{flag} is empty; expected a folder")
    if out.exists() and not out.is_dir():
        raise ValueError(f"{flag} {out} is a file, expected a folder (or a name to create one)")
    anchor = _existing_ancestor(out)
    if not anchor.is_dir():
        raise ValueError(f"{flag} {out}: {anchor} is a file, expected a folder")
    try:
        probe = tempfile.mkdtemp(prefix=".sarbot-probe-", dir=anchor)
    except OSError as err:
        raise ValueError(f"{flag} {out}: cannot write in {anchor} ({err.strerror}); expected a writable folder") from None
    os.rmdir(probe)
    return out


@contextmanager
def staged_files(path: str | Path, flag: str) -> Iterator[Path]:
    """A staging folder for a command's pictures: yields an empty hidden folder; when the block ends without
    an error its files move into ``path`` (made if needed; same-named files replaced, other files kept),
    otherwise it is removed and ``path`` is as it was."""
    out = check_out_dir(path, flag)
    stage = Path(tempfile.mkdtemp(prefix=f".{out.name or 'out'}.partial-", dir=out if out.is_dir() else _existing_ancestor(out)))
    try:
        yield stage
        out.mkdir(parents=True, exist_ok=True)
        for f in sorted(stage.rglob("*")):
            if f.is_file():
                target = out / f.relative_to(stage)
                target.parent.mkdir(parents=True, exist_ok=True)
                os.replace(f, target)
    finally:
        shutil.rmtree(stage, ignore_errors=True)


@contextmanager
def replaced_dir(path: str | Path, flag: str, overwrite: bool, is_previous: Callable[[Path], bool],
                 kind: str) -> Iterator[Path]:
    """A dataset folder: yields an empty hidden staging folder beside ``path`` that takes ``path``'s place when
    the block ends without an error (removed otherwise; ``path`` is then as it was).

    Refused before any work (``ValueError`` naming ``flag``): ``path`` a file or not writable; not empty,
    without ``overwrite``; with ``overwrite``, not a previous export (``is_previous(path)``, ``kind`` names
    what was expected): ``--overwrite`` replaces a previous export, all of it, never other files.
    """
    out = check_out_dir(path, flag)
    if out.is_dir() and any(out.iterdir()):
        if not overwrite:
            raise ValueError(f"{flag} {out} is not empty (use --overwrite to replace a previous export there)")
        if not is_previous(out):
            raise ValueError(f"{flag} {out} is not {kind}: --overwrite replaces only a previous export; "
                             "give a new or empty folder")
    out = out.absolute()  # "." has no name to put a staging folder beside
    anchor = _existing_ancestor(out.parent)
    try:
        stage = Path(tempfile.mkdtemp(prefix=f".{out.name}.partial-", dir=anchor))
    except OSError as err:
        raise ValueError(f"{flag} {out}: cannot write in {anchor} ({err.strerror}), where the export is staged; "
                         "expected a folder whose parent is writable") from None
    try:
        yield stage
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            if out.exists() or out.is_symlink():
                old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
                os.rmdir(old)
                os.rename(out, old)
                try:
                    os.rename(stage, out)
                except OSError:
                    os.rename(old, out)
                    raise
                old.unlink() if old.is_symlink() else shutil.rmtree(old, ignore_errors=True)
            else:
                os.rename(stage, out)
        except OSError as err:
            raise ValueError(f"{flag} {out}: cannot put the finished export there ({err.strerror}); it is not "
                             "written") from None
    finally:
        if stage.exists():
            shutil.rmtree(stage, ignore_errors=True)
