# SPDX-License-Identifier: GPL-3.0-or-later
"""Loading libspall-cli and running spall commands in-process (see spall/__init__.py)."""
import ctypes
import ctypes.util
import os
import shutil
import signal
import subprocess
import threading

_LIBNAME = "libspall-cli.so"
_lock = threading.Lock()
_lib = None

PROGRESS = ctypes.CFUNCTYPE(None, ctypes.c_double, ctypes.c_double, ctypes.c_void_p)


class SpallError(RuntimeError):
    """A spall run failed (exit code 1: divergence, no convergence, I/O, interruption).

    .message is spall's own message; .code the exit code."""

    def __init__(self, message, code=1):
        super().__init__(message)
        self.message = message
        self.code = code


class SpallInputError(SpallError, ValueError):
    """Bad input (exit code 2): the message names the file:line, option or key and the
    valid range."""

    def __init__(self, message, code=2):
        super().__init__(message, code)


class LibraryNotFound(ImportError):
    """libspall-cli could not be found."""


def _candidates():
    here = os.path.dirname(os.path.abspath(__file__))
    env = os.environ.get("SPALL_LIBRARY")
    if env:
        yield env
    yield os.path.join(here, "_lib", _LIBNAME)
    if shutil.which("pkg-config"):
        try:
            libdir = subprocess.run(["pkg-config", "--variable=libdir", "spall"], capture_output=True,
                                    text=True, timeout=10).stdout.strip()
            if libdir:
                yield os.path.join(libdir, _LIBNAME)
        except (OSError, subprocess.SubprocessError):
            pass
    found = ctypes.util.find_library("spall-cli")
    if found:
        yield found
    # a source checkout: python/spall/ -> ../../build
    yield os.path.join(here, "..", "..", "build", _LIBNAME)


def library():
    """The loaded libspall-cli (ctypes.CDLL), found through $SPALL_LIBRARY, the copy
    installed with the package, pkg-config's libdir of spall, the linker's search path,
    or the build/ folder of a source checkout."""
    global _lib
    if _lib is not None:
        return _lib
    tried = []
    for path in _candidates():
        tried.append(path)
        if os.path.sep in path and not os.path.exists(path):
            continue
        try:
            lib = ctypes.CDLL(path)
        except OSError as e:
            tried[-1] += f" ({e})"
            continue
        lib.spall_cli_run.argtypes = [ctypes.c_int, ctypes.POINTER(ctypes.c_char_p),
                                      ctypes.POINTER(ctypes.c_void_p), ctypes.POINTER(ctypes.c_void_p)]
        lib.spall_cli_run.restype = ctypes.c_int
        lib.spall_cli_free.argtypes = [ctypes.c_void_p]
        lib.spall_cli_free.restype = None
        lib.spall_cli_set_progress.argtypes = [PROGRESS, ctypes.c_void_p]
        lib.spall_cli_set_progress.restype = None
        lib.spall_cli_version.restype = ctypes.c_char_p
        _lib = lib
        return lib
    raise LibraryNotFound(
        "spall: libspall-cli.so was not found. Build spall (in the source folder: "
        "cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build; "
        "Debian packages: scripts/install-deps.sh) and either reinstall the package "
        "(pip install --no-build-isolation ./python, which copies it) or set SPALL_LIBRARY to "
        "the library's path. Tried: " + "; ".join(tried))


def _take(lib, p):
    if not p.value:
        return ""
    s = ctypes.string_at(p.value).decode("utf-8", "replace")
    lib.spall_cli_free(p.value)
    return s


def run(args, progress=None, check=True):
    """Run one spall command line in-process: returns (exit code, stdout, stderr).

    The GIL is released while spall runs (ctypes). With check, a non-zero exit code
    raises SpallInputError (2) or SpallError (1) carrying spall's message."""
    lib = library()
    words = [str(a).encode("utf-8") for a in args]
    argv = (ctypes.c_char_p * len(words))(*words)
    out, err = ctypes.c_void_p(), ctypes.c_void_p()
    main = threading.current_thread() is threading.main_thread()
    cb = PROGRESS(0)
    if progress is not None:
        def _cb(t, t_end, user):
            try:
                progress(t, t_end)
            except Exception:  # a failing callback must not unwind through C
                pass
        cb = PROGRESS(_cb)
    with _lock:
        old = signal.getsignal(signal.SIGINT) if main else None
        lib.spall_cli_set_progress(cb, None)
        try:
            rc = lib.spall_cli_run(len(words), argv, ctypes.byref(out), ctypes.byref(err))
        finally:
            lib.spall_cli_set_progress(PROGRESS(0), None)
            if main and old is not None:
                signal.signal(signal.SIGINT, old)  # spall's run handler is gone: Python's again
    o, e = _take(lib, out), _take(lib, err)
    if check and rc != 0:
        raise_for(rc, e)
    return rc, o, e


def error_text(err):
    lines = [l for l in err.splitlines() if l.strip() and not l.startswith("(see 'spall")]
    return "\n".join(lines) if lines else "spall failed"


def raise_for(rc, err):
    msg = error_text(err)
    if rc == 2:
        raise SpallInputError(msg, rc)
    raise SpallError(msg, rc)


def version():
    return library().spall_cli_version().decode()
