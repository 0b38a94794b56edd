#!/usr/bin/env python3
"""Helpers for the bench shell tests: compare JSONL records minus "timing"."""
import json
import sys


def records(path):
    out = []
    with open(path) as f:
        for line in f:
            if line.strip():
                r = json.loads(line)
                r.pop("timing", None)
                out.append(r)
    return sorted(out, key=lambda r: r.get("index", -1))


def main():
    cmd = sys.argv[1]
    if cmd == "same":  # same records (minus timing) in any order
        a, b = records(sys.argv[2]), records(sys.argv[3])
        if a != b:
            sys.exit("records differ: %s vs %s" % (sys.argv[2], sys.argv[3]))
    elif cmd == "indices":  # the match indices of a file, space separated
        print(" ".join(str(r["index"]) for r in records(sys.argv[2])))
    elif cmd == "retime":  # rewrite a run field, as another run would have it
        key, value = sys.argv[3], json.loads(sys.argv[4])
        for r in records(sys.argv[2]):
            r["run"][key] = value
            print(json.dumps(r))
    elif cmd == "setrun":  # set a dotted run field (build.commit), or drop it with "-"
        keys, value = sys.argv[3].split("."), sys.argv[4]
        for r in records(sys.argv[2]):
            obj = r["run"]
            for k in keys[:-1]:
                obj = obj[k]
            if value == "-":
                del obj[keys[-1]]
            else:
                obj[keys[-1]] = json.loads(value)
            print(json.dumps(r))
    else:
        sys.exit("unknown command " + cmd)


main()
