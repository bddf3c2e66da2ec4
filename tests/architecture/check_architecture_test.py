#!/usr/bin/env python3
"""scripts/check-architecture against planted violations, on a temporary copy of the tree
(ARCHITECTURE.md and src/): the clean copy passes; an include or a link of a stage not in
the including stage's column fails, naming file:line and the rule; the checker follows
the table as written (a column edited in the copy changes the verdict); a stage folder
without a row fails; an include loop between a stage's modules fails unless listed, and a
listed loop that is gone fails too.

    check_architecture_test.py SOURCE_DIR
"""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.abspath(sys.argv.pop(1) if len(sys.argv) > 1 else
                       os.path.join(os.path.dirname(__file__), "..", ".."))
CHECKER = os.path.join(ROOT, "scripts", "check-architecture")


class PlantedViolations(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="sitfly-arch-")
        shutil.copy(os.path.join(ROOT, "ARCHITECTURE.md"), self.tmp)
        shutil.copytree(os.path.join(ROOT, "src"), os.path.join(self.tmp, "src"))

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def run_checker(self):
        p = subprocess.run([sys.executable, CHECKER, "--root", self.tmp],
                           capture_output=True, text=True)
        return p.returncode, p.stdout + p.stderr

    def insert_line(self, rel, lineno, text):
        path = os.path.join(self.tmp, rel)
        with open(path, encoding="utf-8") as f:
            lines = f.readlines()
        lines.insert(lineno - 1, text + "\n")
        with open(path, "w", encoding="utf-8") as f:
            f.writelines(lines)

    def edit_table(self, old, new):
        path = os.path.join(self.tmp, "ARCHITECTURE.md")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        self.assertIn(old, text)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text.replace(old, new))

    def test_the_clean_copy_passes(self):
        rc, out = self.run_checker()
        self.assertEqual(rc, 0, out)

    def test_an_include_up_the_pipeline_is_named_with_file_line_and_rule(self):
        self.insert_line("src/reduction/reduce.cpp", 2, '#include "validation/validate.hpp"')
        rc, out = self.run_checker()
        self.assertEqual(rc, 1, out)
        self.assertIn('src/reduction/reduce.cpp:2: reduction includes "validation/validate.hpp"',
                      out)
        self.assertIn("validation is not in reduction's \"may depend on\" column", out)
        self.assertIn("1 violation(s)", out)

    def test_a_link_up_the_pipeline_is_named(self):
        path = os.path.join(self.tmp, "src", "aero", "CMakeLists.txt")
        with open(path, encoding="utf-8") as f:
            n = len(f.readlines())
        with open(path, "a", encoding="utf-8") as f:
            f.write("target_link_libraries(sitfly_aero PUBLIC sitfly_simulation)\n")
        rc, out = self.run_checker()
        self.assertEqual(rc, 1, out)
        self.assertIn(f"src/aero/CMakeLists.txt:{n + 1}: aero links sitfly_simulation", out)

    def test_the_table_as_written_decides(self):
        # Allowed once the column says so ...
        self.insert_line("src/reduction/reduce.cpp", 2, '#include "validation/validate.hpp"')
        self.edit_table("| common, campaign |\n", "| common, campaign, validation |\n")
        rc, out = self.run_checker()
        self.assertEqual(rc, 0, out)
        # ... and a dependency taken out of a column makes its includes violations.
        self.edit_table("| common, aero, Ceres |", "| common, Ceres |")
        rc, out = self.run_checker()
        self.assertEqual(rc, 1, out)
        self.assertIn('identification includes "aero/', out)

    def test_a_stage_without_a_row_fails(self):
        os.mkdir(os.path.join(self.tmp, "src", "newstage"))
        rc, out = self.run_checker()
        self.assertEqual(rc, 1, out)
        self.assertIn("src/newstage/ has no row", out)

    def test_an_include_loop_between_modules_is_named(self):
        # sobol.hpp includes metrics.hpp; metrics.cpp including sobol.hpp closes a loop.
        self.insert_line("src/uncertainty/metrics.cpp", 2, '#include "uncertainty/sobol.hpp"')
        rc, out = self.run_checker()
        self.assertEqual(rc, 1, out)
        self.assertIn("src/uncertainty/: include loop metrics -> sobol -> metrics", out)
        self.assertIn("src/uncertainty/metrics.cpp:2", out)
        # Listed, it passes.
        self.edit_table("  - loop: `src/synth/`: synth -> writer -> synth\n",
                        "  - loop: `src/synth/`: synth -> writer -> synth\n"
                        "  - loop: `src/uncertainty/`: sobol -> metrics -> sobol\n")
        rc, out = self.run_checker()
        self.assertEqual(rc, 0, out)

    def test_a_listed_loop_that_is_gone_fails(self):
        self.edit_table("  - loop: `src/synth/`: synth -> writer -> synth\n",
                        "  - loop: `src/synth/`: synth -> writer -> synth\n"
                        "  - loop: `src/validation/`: validate -> stability -> validate\n")
        rc, out = self.run_checker()
        self.assertEqual(rc, 1, out)
        self.assertIn("the listed include loop of src/validation/ is gone", out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
