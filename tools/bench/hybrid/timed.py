#!/usr/bin/env python3
"""Run one command, its output to a log, and record its wall and CPU time as JSON.

    timed.py --out TIME.json --log LOG [--append] -- COMMAND [ARG...]

TIME.json: {"argv", "wall_s", "cpu_s" (user + system of the command and its children), "returncode"}.
Exits with the command's exit code. Run under a lock, the lock's wait is not timed (the lock wraps
this script, the clock starts here).
"""

import json
import os
import resource
import subprocess
import sys
import time


def main(argv):
    if "--" not in argv:
        print("usage: timed.py --out TIME.json --log LOG [--append] -- COMMAND [ARG...]", file=sys.stderr)
        return 2
    split = argv.index("--")
    options, command = argv[:split], argv[split + 1:]
    out = log = None
    append = False
    i = 0
    while i < len(options):
        if options[i] == "--out":
            out = options[i + 1]
            i += 2
        elif options[i] == "--log":
            log = options[i + 1]
            i += 2
        elif options[i] == "--append":
            append = True
            i += 1
        else:
            print("timed.py: unknown option %s" % options[i], file=sys.stderr)
            return 2
    if not out or not log or not command:
        print("timed.py: --out, --log and a command are required", file=sys.stderr)
        return 2
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    with open(log, "a" if append else "w", encoding="utf-8") as log_file:
        log_file.write("$ %s\n" % " ".join(command))
        log_file.flush()
        try:
            returncode = subprocess.call(command, stdout=log_file, stderr=subprocess.STDOUT,
                                         env=os.environ)
        except OSError as error:
            log_file.write("timed.py: cannot run %s: %s\n" % (command[0], error))
            returncode = 127
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    with open(out, "w", encoding="utf-8") as f:
        json.dump({"argv": command, "wall_s": wall, "cpu_s": cpu, "returncode": returncode}, f, indent=1)
    return returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
