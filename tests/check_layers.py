#!/usr/bin/env python3
"""The layer rule of shared/design/architecture.md, checked on the sources under src/.

    check_layers.py SRC_DIR

Exit status 0 when the rule holds, 1 with one line per broken rule (file:line: what the rule
says, what was found) otherwise, 2 on bad usage. What it checks:

- project includes ("layer/...") against the allowed dependencies, core -> nothing of ours,
  render -> core, cli -> render, core; ui -> render, core; app -> anything; every target's
  include root is src/, so the compiler would accept any of them;
- system headers each layer must not include: core no Qt and no GL/EGL/epoxy, render no Qt,
  cli no Qt at all (it links none), ui no GL header of its own;
- ui draws only through render: no OpenGL call in any spelling (glFoo(, f->glFoo(, .glFoo(),
  and no render (or core) header whose project includes reach a GL header, so that epoxy does
  not leak into ui through render's public headers;
- inside core, each room includes only the rooms below it (base, volume, transfer, scene,
  then cpu and io side by side), so that the volume never depends on how it is drawn or read;
- ITK, GDCM, DCMTK and NIfTI headers only in src/core/io/medical (the medical readers' library);
- no include cycle between modules of a layer (a module is foo.h with foo.cpp; across layers
  the dependency rule forbids one already): a.cpp including b.h
  while b.cpp includes a.h is two classes calling each other back, the knot that the view
  surfaces untied (gl_view_canvas <-> viewport_widget).

Comments and string literals are ignored.
"""

import re
import sys
from pathlib import Path

LAYERS = ("core", "render", "ui", "cli", "app")

# The layers whose headers each layer may include, its own among them.
ALLOWED_DEPENDENCIES = {
    "core": {"core"},
    "render": {"core", "render"},
    "cli": {"core", "render", "cli"},
    "ui": {"core", "render", "ui"},
    "app": set(LAYERS),
}

# Core's rooms, each allowed the rooms below it and itself: the volume and its data know
# nothing of transfer functions, scenes, renderers or files; cpu (the renderers) and io (the
# files) sit side by side on top and do not include each other.
CORE_ROOM_DEPENDENCIES = {
    "base": {"base"},
    "volume": {"base", "volume"},
    "transfer": {"base", "volume", "transfer"},
    "scene": {"base", "volume", "transfer", "scene"},
    "cpu": {"base", "volume", "transfer", "scene", "cpu"},
    "io": {"base", "volume", "transfer", "scene", "io"},
}

# Files of shaders/ that are valid C++ too: core reads the constants and the jitter hash it
# shares with the GLSL ray marcher from them (core/base/shader_constants.h, cpu_ray_marcher.cpp).
SHARED_SHADER_FILES = {"ray_march_constants.glsl", "jitter_fraction.glsl"}
SHARED_SHADER_LAYERS = {"core"}

QT = re.compile(r"(Q[A-Za-z0-9_]*|Qt[A-Za-z0-9_]*/.*|q[a-z0-9_]*\.h)$")
GL = re.compile(r"(epoxy|GL|GLES[0-9]*|EGL|KHR)/.*$")
QT_GL_FUNCTIONS = re.compile(r"(QtOpenGL/)?QOpenGL(Extra)?Functions.*$")

# Per layer: (pattern of a system header it must not include, what the rule says).
FORBIDDEN_SYSTEM_HEADERS = {
    "core": [(QT, "core uses no Qt"), (GL, "core uses no OpenGL, EGL or epoxy")],
    "render": [(QT, "render uses no Qt")],
    "cli": [(QT, "cli uses no Qt (no widgets; it links no Qt library at all)")],
    "ui": [
        (GL, "ui draws only through render, so it includes no GL header of its own"),
        (QT_GL_FUNCTIONS, "ui draws only through render, so it needs no Qt GL function table"),
    ],
    "app": [],
}

# The medical libraries' headers (ITK's are heavy: keep them in the few files that need them):
# only the medical readers' folder includes them, so nothing else pays for them or depends on them.
MEDICAL = re.compile(r"(itk[A-Za-z0-9_]*\.h|gdcm[A-Za-z0-9_]*\.h|nifti[0-9]?_io\.h|nifti[12]\.h|znzlib\.h)$")
MEDICAL_FOLDER = "core/io/medical/"

# An OpenGL call in any spelling: glClear(, f->glClear(, ctx.glClear(, QOpenGLFunctions::glClear(.
GL_CALL = re.compile(r"(?<![A-Za-z0-9_])gl[A-Z][A-Za-z0-9_]*\s*\(")

INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*([<"])([^>"]+)[>"]', re.MULTILINE)


def blank(text, start, end):
    """The text from start to end with everything but newlines made spaces."""
    return re.sub(r"[^\n]", " ", text[start:end])


def identifier_char(text):
    return bool(text) and (text.isalnum() or text == "_")


def strip_code(text):
    """The text with comments and string and character literals made spaces, line numbers
    unchanged; a quoted #include keeps its path."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            end = text.find("\n", i)
            end = n if end < 0 else end
            out.append(blank(text, i, end))
            i = end
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(blank(text, i, end))
            i = end
        elif c == '"' and text[i - 1 : i] == "R" and not identifier_char(text[i - 2 : i - 1]):
            delimiter = text[i + 1 : text.find("(", i)]
            end = text.find(")" + delimiter + '"', i)
            end = n if end < 0 else end + len(delimiter) + 2
            out.append(blank(text, i, end))
            i = end
        elif c == '"' or (c == "'" and not identifier_char(text[i - 1 : i])):  # not 1'000
            end = i + 1
            while end < n and text[end] not in (c, "\n"):
                end += 2 if text[end] == "\\" else 1
            end = min(end + 1, n)
            line_start = text.rfind("\n", 0, i) + 1
            is_include = re.match(r"[ \t]*#[ \t]*include", text[line_start:i])
            out.append(text[i:end] if is_include else blank(text, i, end))
            i = end
        else:
            out.append(c)
            i += 1
    return "".join(out)


class Source:
    """One file under src/: its layer, includes (line, kind, path) and comment-free code."""

    def __init__(self, root, path):
        self.relative = path.relative_to(root).as_posix()
        self.layer = self.relative.split("/", 1)[0]
        text = path.read_text(encoding="utf-8", errors="replace")
        self.code = strip_code(text)
        self.includes = [
            (self.code.count("\n", 0, m.start()) + 1, m.group(1), m.group(2))
            for m in INCLUDE.finditer(self.code)
        ]


class Checker:
    def __init__(self, root):
        self.root = Path(root)
        self.sources = {}
        for layer in LAYERS:
            for path in sorted((self.root / layer).rglob("*")):
                if path.suffix in (".h", ".cpp") and path.is_file():
                    source = Source(self.root, path)
                    self.sources[source.relative] = source
        self.violations = []

    def report(self, source, line, message):
        self.violations.append(f"{self.root.name}/{source.relative}:{line}: {message}")

    def gl_chain(self, relative):
        """The shortest chain of project includes from `relative` to a GL system header, e.g.
        ["render/volume_textures.h", "render/gl_object.h", "<epoxy/gl.h>"], or None."""
        parents, queue = {relative: None}, [relative]
        for current in queue:  # breadth first, so the chain printed is a shortest one
            source = self.sources.get(current)
            for _, kind, path in source.includes if source else ():
                if kind == "<" and GL.match(path):
                    chain = [f"<{path}>"]
                    while current:
                        chain.insert(0, current)
                        current = parents[current]
                    return chain
                if kind == '"' and path not in parents:
                    parents[path] = current
                    queue.append(path)
        return None

    def check_project_include(self, source, line, path):
        target = path.split("/", 1)[0]
        allowed = ALLOWED_DEPENDENCIES[source.layer]
        if target in LAYERS:
            if target not in allowed:
                self.report(
                    source, line,
                    f"{source.layer} may include {', '.join(sorted(allowed))} only, "
                    f'found "{path}" (a {target} header)')
            elif source.layer == "core" and target == "core":
                self.check_core_room(source, line, path)
            elif source.layer == "ui" and target != "ui":
                chain = self.gl_chain(path)
                if chain:
                    self.report(
                        source, line,
                        f'ui must not see OpenGL headers, found "{path}", which brings in '
                        f"{chain[-1]} ({' -> '.join(chain)}); draw through a render header "
                        "that keeps GL in its .cpp")
        elif path in SHARED_SHADER_FILES:
            if source.layer not in SHARED_SHADER_LAYERS:
                self.report(
                    source, line,
                    f'"{path}" is included by core only; use core/base/shader_constants.h')
        else:
            self.report(
                source, line,
                f'project includes are written from src/ ("core/...", "render/...", ...), '
                f'found "{path}"')

    def check_core_room(self, source, line, path):
        room = source.relative.split("/")[1]
        target = path.split("/")[1]
        allowed = CORE_ROOM_DEPENDENCIES.get(room)
        if allowed is None:
            self.report(source, line, f"core/{room} is not one of core's rooms "
                        f"({', '.join(CORE_ROOM_DEPENDENCIES)}); add it to check_layers.py")
        elif target not in allowed:
            self.report(
                source, line,
                f"core/{room} may include core/{{{', '.join(sorted(allowed))}}} only, "
                f'found "{path}" (core/{target} sits above it)')

    def check_includes(self, source):
        for line, kind, path in source.includes:
            if kind == '"':
                self.check_project_include(source, line, path)
                continue
            for pattern, rule in FORBIDDEN_SYSTEM_HEADERS[source.layer]:
                if pattern.match(path):
                    self.report(source, line, f"{rule}, found <{path}>")
            medical = MEDICAL.match(path.rsplit("/", 1)[-1]) or path.startswith("dcmtk/")
            if medical and not source.relative.startswith(MEDICAL_FOLDER):
                self.report(source, line, "only src/core/io/medical includes ITK, GDCM, DCMTK "
                            f"or NIfTI headers, found <{path}>")

    def check_gl_calls(self, source):
        for match in GL_CALL.finditer(source.code):
            line = source.code.count("\n", 0, match.start()) + 1
            start = source.code.rfind("\n", 0, match.start()) + 1
            end = source.code.find("\n", match.end())
            text = source.code[start : end if end >= 0 else None].strip()
            self.report(source, line,
                        f"ui draws only through render, found an OpenGL call: {text}")

    def check_module_cycles(self):
        """Reports each cycle of modules once, at the include that closes it."""
        modules = {}
        for relative, source in self.sources.items():
            module = relative.rsplit(".", 1)[0]
            for line, kind, path in source.includes:
                target = path.rsplit(".", 1)[0]
                # Within a layer: a cycle across layers breaks the dependency rule already.
                same_layer = path.split("/", 1)[0] == source.layer
                if kind == '"' and target != module and path in self.sources and same_layer:
                    modules.setdefault(module, []).append((target, source, line))
        done, on_path = set(), []

        def visit(module):
            on_path.append(module)
            for target, source, line in modules.get(module, ()):
                if target in on_path:
                    cycle = on_path[on_path.index(target):] + [target]
                    self.report(source, line, "include cycle between modules: " +
                                " -> ".join(cycle))
                elif target not in done:
                    visit(target)
            on_path.pop()
            done.add(module)

        for module in sorted(modules):
            if module not in done:
                visit(module)

    def run(self):
        for source in self.sources.values():
            self.check_includes(source)
            if source.layer == "ui":
                self.check_gl_calls(source)
        self.check_module_cycles()
        return self.violations


def main(argv):
    if len(argv) != 2 or not Path(argv[1]).is_dir():
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    checker = Checker(argv[1])
    violations = checker.run()
    if violations:
        print("layer rule broken (shared/design/architecture.md, tests/check_layers.py):")
        for entry in violations:
            print(f"  {entry}")
        return 1
    print(f"layer rule holds in {len(checker.sources)} files: each layer includes only the "
          "layers it may use, and core's rooms only those below them; no Qt in core, render or "
          "cli; no GL headers in core; ui neither calls GL nor sees its headers; no include "
          "cycle between modules; ITK, GDCM, DCMTK and NIfTI only in core/io/medical")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
