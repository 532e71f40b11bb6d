#!/usr/bin/env python3
"""The layer check catches what it forbids: each test copies src/ to a temporary folder, plants
one violation, runs tests/check_layers.py on the copy and expects it to fail naming the planted
file and line; the untouched copy, and harmless look-alikes, pass.

    check_layers_test.py SRC_DIR
"""

import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

CHECK = Path(__file__).with_name("check_layers.py")
SOURCE_DIR = None  # set from argv


class PlantedViolations(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory(prefix="voxscope-layers-")
        self.src = Path(self.folder.name) / "src"
        shutil.copytree(SOURCE_DIR, self.src, ignore=shutil.ignore_patterns("*.txt"))

    def tearDown(self):
        self.folder.cleanup()

    def plant(self, relative, text):
        """Appends `text` to src/`relative` (made if new); returns the line of its first line."""
        path = self.src / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        old = path.read_text() if path.exists() else ""
        if old and not old.endswith("\n"):
            old += "\n"
        path.write_text(old + text)
        return old.count("\n") + 1

    def check(self):
        result = subprocess.run([sys.executable, str(CHECK), str(self.src)],
                                capture_output=True, text=True)
        return result.returncode, result.stdout + result.stderr

    def assert_caught(self, relative, line, *words):
        status, output = self.check()
        self.assertEqual(status, 1, output)
        broken = [entry for entry in output.splitlines() if entry.startswith("  ")]
        where = f"src/{relative}:{line}:"
        hits = [entry for entry in broken if entry.strip().startswith(where)]
        self.assertEqual(len(hits), 1, f"expected one report at {where}\n{output}")
        for word in words:
            self.assertIn(word, hits[0])
        self.assertEqual(len(broken), 1, f"only the planted violation is reported\n{output}")

    def test_clean_tree_passes(self):
        status, output = self.check()
        self.assertEqual(status, 0, output)
        self.assertIn("layer rule holds", output)

    def test_core_including_ui(self):
        line = self.plant("core/volume/volume.h", '#include "ui/x.h"\n')
        self.assert_caught("core/volume/volume.h", line, "core may include core only", "ui/x.h")

    def test_core_volume_including_core_transfer(self):
        line = self.plant("core/volume/histogram.cpp", '#include "core/transfer/transfer_function.h"\n')
        self.assert_caught("core/volume/histogram.cpp", line, "core/volume may include",
                           "core/transfer sits above it")

    def test_core_base_including_core_io(self):
        line = self.plant("core/base/image.cpp", '#include "core/io/raw_loader.h"\n')
        self.assert_caught("core/base/image.cpp", line, "core/base may include core/{base} only")

    def test_core_cpu_and_io_do_not_include_each_other(self):
        line = self.plant("core/cpu/pixel_rays.cpp", '#include "core/io/scene_io.h"\n')
        self.assert_caught("core/cpu/pixel_rays.cpp", line, "core/io sits above it")

    def test_core_medical_io_including_core_cpu(self):
        line = self.plant("core/io/medical/regular_file.cpp",
                          '#include "core/cpu/fast/fast_tables.h"\n')
        self.assert_caught("core/io/medical/regular_file.cpp", line, "core/cpu sits above it")

    def test_core_room_not_in_the_table(self):
        line = self.plant("core/extra/thing.cpp", '#include "core/base/check.h"\n')
        self.assert_caught("core/extra/thing.cpp", line, "core/extra is not one of core's rooms")

    def test_core_including_render(self):
        line = self.plant("core/base/image.cpp", '#include "render/frame.h"\n')
        self.assert_caught("core/base/image.cpp", line, '"render/frame.h"')

    def test_core_including_qwidget(self):
        line = self.plant("core/scene/scene.cpp", "#include <QWidget>\n")
        self.assert_caught("core/scene/scene.cpp", line, "core uses no Qt", "<QWidget>")

    def test_core_including_epoxy(self):
        line = self.plant("core/volume/downsample.cpp", "#include <epoxy/gl.h>\n")
        self.assert_caught("core/volume/downsample.cpp", line, "core uses no OpenGL",
                           "<epoxy/gl.h>")

    def test_itk_outside_the_medical_readers(self):
        line = self.plant("core/volume/volume.h", "#include <itkImage.h>\n")
        self.assert_caught("core/volume/volume.h", line, "only src/core/io/medical", "itkImage.h")

    def test_dcmtk_in_cli(self):
        line = self.plant("cli/info_command.cpp", "#include <dcmtk/dcmdata/dcfilefo.h>\n")
        self.assert_caught("cli/info_command.cpp", line, "only src/core/io/medical",
                           "dcmtk/dcmdata/dcfilefo.h")

    def test_gdcm_in_cli(self):
        line = self.plant("cli/info_command.cpp", "#include <gdcmReader.h>\n")
        self.assert_caught("cli/info_command.cpp", line, "gdcmReader.h")

    def test_render_including_qstring(self):
        line = self.plant("render/frame.cpp", "#include <QString>\n")
        self.assert_caught("render/frame.cpp", line, "render uses no Qt", "<QString>")

    def test_render_including_ui(self):
        line = self.plant("render/frame.h", '#include "ui/shell/main_window.h"\n')
        self.assert_caught("render/frame.h", line, "render may include core, render only")

    def test_cli_including_ui(self):
        line = self.plant("cli/info_command.cpp", '#include "ui/shell/main_window.h"\n')
        self.assert_caught("cli/info_command.cpp", line, "cli may include cli, core, render only",
                           '"ui/shell/main_window.h"')

    def test_cli_including_qt_widgets(self):
        line = self.plant("cli/render_command.cpp", "#include <QtWidgets/QApplication>\n")
        self.assert_caught("cli/render_command.cpp", line, "cli uses no Qt")

    def test_ui_gl_call_through_functions_pointer(self):
        planted = "void planted(QOpenGLFunctions* f) { f->glClear(GL_COLOR_BUFFER_BIT); }\n"
        line = self.plant("ui/panels/outliner_panel.cpp", planted)
        self.assert_caught("ui/panels/outliner_panel.cpp", line, "OpenGL call", "f->glClear(")

    def test_ui_gl_call_spellings(self):
        path = self.src / "ui/panels/properties_panel.cpp"
        original = path.read_text()
        for call in ("glClear(0);", "context.glFinish();", "functions()->glFlush ();",
                     "QOpenGLFunctions::glClearColor(0, 0, 0, 1);"):
            with self.subTest(call=call):
                line = self.plant("ui/panels/properties_panel.cpp", f"void planted() {{ {call} }}\n")
                self.assert_caught("ui/panels/properties_panel.cpp", line, "OpenGL call")
                path.write_text(original)

    def test_ui_including_epoxy(self):
        line = self.plant("ui/panels/outliner_panel.h", "#include <epoxy/gl.h>\n")
        self.assert_caught("ui/panels/outliner_panel.h", line, "no GL header", "<epoxy/gl.h>")

    def test_ui_including_a_render_header_that_reaches_epoxy(self):
        self.plant("render/planted_gl.h", "#pragma once\n#include <epoxy/gl.h>\n")
        self.plant("render/planted_wrapper.h", '#pragma once\n#include "render/planted_gl.h"\n')
        line = self.plant("ui/planted.cpp", '#include "render/planted_wrapper.h"\n')
        self.assert_caught(
            "ui/planted.cpp", line, "ui must not see OpenGL headers",
            "render/planted_wrapper.h -> render/planted_gl.h -> <epoxy/gl.h>")

    def test_ui_including_a_real_render_gl_header(self):
        line = self.plant("ui/planted.cpp", '#include "render/gl_object.h"\n')
        self.assert_caught("ui/planted.cpp", line, "ui must not see OpenGL headers")

    def test_an_include_cycle_between_two_modules(self):
        # The knot the view surfaces untied: each file including the other's header.
        self.plant("ui/planted_view.h", "#pragma once\nclass PlantedView {};\n")
        self.plant("ui/planted_canvas.h", "#pragma once\nclass PlantedCanvas {};\n")
        self.plant("ui/planted_view.cpp", '#include "ui/planted_view.h"\n')
        self.plant("ui/planted_view.cpp", '#include "ui/planted_canvas.h"\n')
        self.plant("ui/planted_canvas.cpp", '#include "ui/planted_view.h"\n')
        status, output = self.check()
        self.assertEqual(status, 1, output)
        self.assertIn("include cycle between modules", output)
        self.assertTrue("ui/planted_view -> ui/planted_canvas -> ui/planted_view" in output or
                        "ui/planted_canvas -> ui/planted_view -> ui/planted_canvas" in output,
                        output)
        self.assertEqual(output.count("include cycle"), 1, output)

    def test_look_alikes_pass(self):
        # Comments, strings and names that merely contain gl... are no GL calls or includes.
        self.plant("ui/planted.cpp",
                   "// f->glClear() would be wrong here; #include <epoxy/gl.h> too\n"
                   '/* glFinish(); */ const char* text = "glFlush()";\n'
                   "int value = 1'000; int toglow(int); int y = toglow(2);\n")
        self.plant("core/base/planted.h", '// #include "ui/x.h"\n')
        status, output = self.check()
        self.assertEqual(status, 0, output)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__.strip().splitlines()[-1].strip())
    SOURCE_DIR = Path(sys.argv.pop(1)).resolve()
    unittest.main(verbosity=2)
