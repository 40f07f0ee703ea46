#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""libglint exports only the SDK, and plugins link against nothing else.

  check_exports.py LIBGLINT INCLUDE_DIR PLUGIN...

1. Every glint:: symbol libglint exports (nm -D, demangled) belongs to a declaration that a header
   in INCLUDE_DIR marks GLINT_API (glint/api.h): the engine's internals are not linkable.
2. Every glint:: symbol a plugin imports is one libglint exports, and no plugin needs a Glint
   library other than libglint: a plugin built against anything but the SDK fails here, even
   where the dynamic loader would only find out when the plugin is used.
Exits 1 listing each offending symbol.
"""
import pathlib
import re
import subprocess
import sys

# Prefixes the demangler puts before the entity a symbol belongs to.
DECORATIONS = ("typeinfo name for ", "typeinfo for ", "vtable for ", "VTT for ",
               "construction vtable for ", "guard variable for ", "non-virtual thunk to ",
               "virtual thunk to ", "covariant return thunk to ")


def api_names(include_dir):
    """Names the SDK headers mark GLINT_API: classes and structs, and free functions."""
    names = set()
    for header in sorted(pathlib.Path(include_dir).glob("*.h")):
        text = header.read_text()
        names.update(re.findall(r"\b(?:class|struct)\s+GLINT_API\s+(\w+)", text))
        # Functions: `GLINT_API <return type> name(` on one declaration.
        for decl in re.findall(r"GLINT_API\s+([^;{(]*?\w+)\s*\(", text):
            names.add(decl.split()[-1].lstrip("*&"))
    return names


def symbols(library, which):
    out = subprocess.run(["nm", "-D", "-C", which, library], capture_output=True, text=True,
                         check=True).stdout
    result = set()
    for line in out.splitlines():
        # "<address> <type> <name>" for defined symbols, "<spaces> U <name>" for undefined ones.
        parts = line.split(None, 2) if which == "--defined-only" else line.split(None, 1)
        if len(parts) >= 2:
            result.add(parts[-1].strip())
    return result


def glint_entity(symbol):
    """The first name inside namespace glint that a demangled symbol belongs to, or None."""
    for decoration in DECORATIONS:
        if symbol.startswith(decoration):
            symbol = symbol[len(decoration):]
    match = re.match(r"(?:\[abi:\w+\]\s*)?glint::(\w+)", symbol)
    return match.group(1) if match else None


def needed(library):
    out = subprocess.run(["readelf", "-d", library], capture_output=True, text=True,
                         check=True).stdout
    return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out)


def main():
    if len(sys.argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    library, include_dir, plugins = sys.argv[1], sys.argv[2], sys.argv[3:]
    allowed = api_names(include_dir)
    failures = []

    exported = symbols(library, "--defined-only")
    glint_exports = {s for s in exported if glint_entity(s)}
    for symbol in sorted(glint_exports):
        if glint_entity(symbol) not in allowed:
            failures.append(f"{library}: exports {symbol}, which no SDK header marks GLINT_API")
    if not glint_exports:
        failures.append(f"{library}: exports no glint:: symbol at all (is this libglint?)")

    libglint = pathlib.Path(library).name.split(".so")[0]  # libglint
    for plugin in plugins:
        for symbol in sorted(symbols(plugin, "--undefined-only")):
            if glint_entity(symbol) and symbol not in exported:
                failures.append(f"{plugin}: needs {symbol}, which libglint does not export")
        for lib in needed(plugin):
            if lib.startswith("libglint") and not lib.startswith(libglint + ".so"):
                failures.append(f"{plugin}: links {lib}; plugins may link only {libglint}")

    for failure in failures:
        print(failure)
    print(f"sdk.exports: libglint exports {len(glint_exports)} glint:: symbols of "
          f"{len(allowed)} GLINT_API names; {len(plugins)} plugins checked; "
          f"{len(failures)} problems", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
