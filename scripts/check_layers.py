#!/usr/bin/python3
"""Fails when an #include of src/ or render/ points up the layers.

  scripts/check_layers.py LAYERS_FILE [ROOT]

LAYERS_FILE is written by CMakeLists.txt (capsim_layer): one line per layer,
bottom first, "library: folder folder ...". The folders, in that order, are a
total order: a file in folder F may include a header of F itself or of a
folder listed before F, never of one after it (so also not a peer listed
after it in the same layer). CMake runs this before it compiles anything
(target capsim_layers) and ctest runs it as `layers`; the build of a wrong-way
include fails here with file, line and both folders."""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"/]+)/[^"]+"')


def read_layers(path):
    order, layer_of = [], {}
    with open(path) as f:
        for line in f:
            if not line.strip():
                continue
            layer, folders = line.split(":", 1)
            for folder in folders.split():
                order.append(folder)
                layer_of[folder] = layer.strip()
    return order, layer_of


def source_files(root, folder):
    base = os.path.join(root, "render" if folder == "render" else os.path.join("src", folder))
    for dirpath, _, files in os.walk(base):
        for name in sorted(files):
            if name.endswith((".hpp", ".cpp", ".hpp.in")):
                yield os.path.join(dirpath, name)


def upward_includes(root, order, layer_of):
    rank = {folder: k for k, folder in enumerate(order)}
    problems = []
    for folder in order:
        for path in source_files(root, folder):
            with open(path) as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m or m.group(1) not in rank or rank[m.group(1)] <= rank[folder]:
                        continue
                    target = m.group(1)
                    problems.append(f"{os.path.relpath(path, root)}:{number}: {folder} ({layer_of[folder]}) includes "
                                    f"{target}/ ({layer_of[target]}), which comes after it in the layers")
    return problems


def unlisted_folders(root, order):
    present = {d for d in os.listdir(os.path.join(root, "src")) if os.path.isdir(os.path.join(root, "src", d))}
    return sorted(present - set(order))


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    root = sys.argv[2] if len(sys.argv) == 3 else os.path.join(os.path.dirname(__file__), "..")
    order, layer_of = read_layers(sys.argv[1])
    problems = upward_includes(root, order, layer_of)
    problems += [f"src/{d}/ is in no layer of CMakeLists.txt (capsim_layer)" for d in unlisted_folders(root, order)]
    for p in problems:
        print("check_layers: " + p, file=sys.stderr)
    if problems:
        return 1
    print(f"check_layers: {len(order)} folders, no include points up")
    return 0


if __name__ == "__main__":
    sys.exit(main())
