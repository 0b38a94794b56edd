"""A port offset no other net test on this machine holds: an flock on
/tmp/soccerbench-net-offset-N.lock, kept while the returned file is open (the same
files as port_offset.h and serve_client_test.sh). A bind that succeeds proves
nothing for the multicast ports, which receivers share (SO_REUSEADDR); the lock
does, so two suites at once never play on one offset.
"""
import fcntl
import os
import socket

FIRST, LAST, STEP = 2000, 8990, 10  # serve's ports at offsets 10 apart never overlap


def _command_port_free(port):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        s.bind(("127.0.0.1", port))
        return True
    except OSError:
        return False
    finally:
        s.close()


def claim():
    """(offset, lock file): the offset is ours until the file is closed."""
    for off in range(FIRST, LAST + 1, STEP):
        path = "/tmp/soccerbench-net-offset-%d.lock" % off
        try:
            fd = os.open(path, os.O_RDONLY | os.O_CREAT, 0o666)
        except OSError:
            continue  # another user's file: theirs
        try:
            os.fchmod(fd, 0o666)
        except OSError:
            pass
        f = os.fdopen(fd, "rb")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            continue
        if _command_port_free(20011 + off):
            return off, f
        f.close()
    raise RuntimeError("no free net test port offset in %d..%d" % (FIRST, LAST))
