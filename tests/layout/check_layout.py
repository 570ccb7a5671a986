#!/usr/bin/env python3
"""The layout rules of the code base, checked (ctest: layout_*).

  check_layout.py SOURCE_DIR {includes|sizes|all} [--list]

includes: every #include "..." of a project file points to a folder that the
    file's folder may use (LAYERS below): parser <- core <- {planner,
    validator}, and inside planner/ analysis <- heuristics <- search <- output.
    A heuristic that includes the search, or an analysis that includes a
    heuristic, fails here even where the linker would not notice (headers).
sizes: no folder holds more than MAX_MODULES modules (a module is a .h/.cc
    pair or a lone file); no file is longer than MAX_FILE_LINES; no function
    body is longer than MAX_FUNCTION_LINES (found by brace matching on code
    with comments and strings removed: a function is a top-level or
    class-level block whose header has a parameter list).
--list prints every function over the limit with its length.
"""
import os
import re
import sys

MAX_MODULES = 13
MAX_FILE_LINES = 600
MAX_FUNCTION_LINES = 80

# Folder -> the folders its files may include (besides itself). Folders not
# listed (tests/, fuzz/, domains/, bench/) may include anything.
LAYERS = {
    "parser": [],
    "core/task": [],
    "core/typecheck": ["parser", "core/task"],
    "core/ground": ["parser", "core/task", "core/typecheck"],
    "core/sim": ["core/task"],
    "core/load": ["parser", "core/task", "core/typecheck", "core/ground", "core/sim"],
    "core/policy": ["core/task", "core/sim"],
    "planner/analysis": ["core/task", "core/policy"],
    "planner/heuristics": ["core/task", "core/policy", "planner/analysis"],
    "planner/search": ["core/task", "core/sim", "core/policy", "planner/analysis", "planner/heuristics"],
    "planner/universal": ["core/task", "core/sim", "core/load", "core/policy", "planner/analysis",
                          "planner/heuristics", "planner/search"],
    "planner/output": ["core/task", "core/sim", "core/policy", "planner/analysis", "planner/search"],
    "planner": ["parser", "core/task", "core/typecheck", "core/ground", "core/sim", "core/load", "core/policy",
                "planner/analysis", "planner/heuristics", "planner/search", "planner/universal",
                "planner/output"],
    "validator": ["parser", "core/task", "core/typecheck", "core/ground", "core/sim", "core/load", "core/policy"],
}
SOURCE_ROOTS = ("parser", "core", "planner", "validator")
EXTS = (".h", ".cc", ".c", ".yy", ".ll")


def project_files(src):
    for root in SOURCE_ROOTS:
        for d, _, files in os.walk(os.path.join(src, root)):
            for f in sorted(files):
                if f.endswith(EXTS):
                    yield os.path.relpath(os.path.join(d, f), src)


def folder_of(path):
    d = os.path.dirname(path)
    while d and d not in LAYERS:
        d = os.path.dirname(d)
    return d


def check_includes(src):
    errors = []
    inc = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
    for path in project_files(src):
        mine = folder_of(path)
        if mine not in LAYERS:
            continue
        allowed = set(LAYERS[mine]) | {mine}
        with open(os.path.join(src, path), encoding="utf-8", errors="replace") as f:
            for n, line in enumerate(f, 1):
                m = inc.match(line)
                if not m or "/" not in m.group(1):
                    continue
                target = folder_of(m.group(1))
                if target in LAYERS and target not in allowed:
                    errors.append(f"{path}:{n}: {mine}/ may not include {m.group(1)} ({target}/)")
    return errors


def strip_code(text):
    """Comments and string/char literals replaced by spaces, newlines kept."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def long_functions(path, text):
    """(name, first line, length) of every function body over the limit."""
    code = strip_code(text)
    found = []
    stack = []  # (kind, start line, header)
    line = 1
    header_start = 0
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == "{":
            header = code[header_start:i]
            in_function = any(k == "fn" for k, _, _ in stack)
            is_fn = (not in_function and re.search(r"\)\s*(const|override|final|noexcept|->[^;{]*|mutable|\s)*$", header)
                     and not re.search(r"\b(if|for|while|switch|catch)\s*\(", header.split("\n")[-1])
                     and not re.search(r"=\s*\[", header))
            stack.append(("fn" if is_fn else "block", line, header))
            header_start = i + 1
        elif c == "}":
            if stack:
                kind, start, header = stack.pop()
                if kind == "fn" and line - start + 1 > MAX_FUNCTION_LINES:
                    name = re.findall(r"([~\w:]+)\s*\(", header)
                    found.append((name[0] if name else "?", start, line - start + 1))
            header_start = i + 1
        elif c == ";":
            header_start = i + 1
    return found


def check_sizes(src, listing):
    errors = []
    modules = {}
    for path in project_files(src):
        d = os.path.dirname(path)
        stem = os.path.splitext(os.path.basename(path))[0]
        modules.setdefault(d, set()).add(stem)
        with open(os.path.join(src, path), encoding="utf-8", errors="replace") as f:
            text = f.read()
        lines = text.count("\n")
        if lines > MAX_FILE_LINES:
            errors.append(f"{path}: {lines} lines (at most {MAX_FILE_LINES})")
        if path.endswith((".h", ".cc", ".c")):
            for name, start, length in long_functions(path, text):
                errors.append(f"{path}:{start}: function {name} is {length} lines (at most {MAX_FUNCTION_LINES})")
    for d, stems in sorted(modules.items()):
        if len(stems) > MAX_MODULES:
            errors.append(f"{d}/: {len(stems)} modules (at most {MAX_MODULES}): {' '.join(sorted(stems))}")
    return errors


def main():
    if len(sys.argv) < 3 or sys.argv[2] not in ("includes", "sizes", "all"):
        print(__doc__)
        return 2
    src, what = sys.argv[1], sys.argv[2]
    errors = []
    if what in ("includes", "all"):
        errors += check_includes(src)
    if what in ("sizes", "all"):
        errors += check_sizes(src, "--list" in sys.argv)
    for e in errors:
        print(e)
    print(f"layout {what}: {len(errors)} problem(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
