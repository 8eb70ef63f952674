"""What the workflow's job scripts share: running a command so that a job killed by its scheduler
(SIGTERM, then SIGKILL) fails and is retried, while a command that merely failed (a bad mesh)
is recorded and lets the job succeed; and writing a job record atomically."""
import json
import os
import signal
import socket
import subprocess
import sys
import time


def run_command(command, env=None):
    """Run command; -> (exit code, seconds). Exits this process (the job fails) when the job was
    signalled or the command was killed by SIGTERM/SIGKILL/SIGINT."""
    killed = []
    proc = subprocess.Popen(command, env=env)

    def forward(num, _frame):
        killed.append(num)
        try:
            proc.send_signal(num)
        except ProcessLookupError:
            pass
    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(s, forward)
    began = time.monotonic()
    rc = proc.wait()
    if killed or rc in (-signal.SIGTERM, -signal.SIGKILL, -signal.SIGINT):
        sys.stderr.write("job killed (signal %s): not recorded, so that a retry runs it again\n"
                         % (killed[0] if killed else -rc))
        sys.exit(128 + (killed[0] if killed else -rc))
    return rc, time.monotonic() - began


def write_record(path, record):
    record = dict(record, host=socket.gethostname(), finished_utc=time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()))
    tmp = "%s.tmp-%d" % (path, os.getpid())
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(record, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, path)
