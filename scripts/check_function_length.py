#!/usr/bin/env python3
"""Lists the functions of the C++ sources longer than a limit (default 80 lines, body included).

Usage: check_function_length.py [--limit N] DIR...   exit 1 when one is found.

A light parser, not a compiler: comments, strings and character literals are blanked, then the
braces are matched. A brace opens a function body when it follows a ')' (possibly with
qualifiers such as const, override, noexcept, an initialiser list or a trailing return type)
at namespace or class scope; lambdas and blocks inside a function count as part of it.
"""
import argparse
import pathlib
import re
import sys


def blank_literals(text):
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i)); i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else c); i = j
        else:
            out.append(c); i += 1
    return "".join(out)


CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|try)\b\s*(\(|$)")
SCOPE = re.compile(r"\b(namespace|class|struct|union|enum)\b")


def functions(path):
    text = blank_literals(path.read_text())
    stack = []  # (kind, start line)
    head_start = 0
    line = 1
    found = []
    for pos, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c in ";":
            head_start = pos + 1
        elif c == "{":
            head = text[head_start:pos].strip()
            outer = stack[-1][0] if stack else "namespace"
            if outer in ("namespace", "class"):
                if SCOPE.search(head) and ")" not in head.split("(")[0]:
                    kind = "namespace" if "namespace" in head else "class"
                elif ")" in head and not CONTROL.search(head) and not head.endswith("="):
                    kind = "function"
                else:
                    kind = "block"
            else:
                kind = "block"
            stack.append((kind, line, head))
            head_start = pos + 1
        elif c == "}":
            if stack:
                kind, start, head = stack.pop()
                if kind == "function":
                    name = re.sub(r"\s+", " ", head.split("(")[0]).split(" ")[-1]
                    found.append((start, line - start + 1, name))
            head_start = pos + 1
    return found


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--limit", type=int, default=80)
    parser.add_argument("dirs", nargs="+")
    args = parser.parse_args()
    long_ones = []
    for d in args.dirs:
        for path in sorted(pathlib.Path(d).rglob("*")):
            if path.suffix in (".cpp", ".hpp"):
                for start, length, name in functions(path):
                    if length > args.limit:
                        long_ones.append(f"{path}:{start}: {name} is {length} lines (limit {args.limit})")
    for entry in long_ones:
        print(entry)
    if long_ones:
        print(f"{len(long_ones)} function(s) over {args.limit} lines", file=sys.stderr)
        return 1
    print(f"no function over {args.limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
