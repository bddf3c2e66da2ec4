#!/usr/bin/env python3
"""scripts/check-function-length against planted sources in a temporary tree: a function
of 121 lines (opening to closing brace) fails, naming file:line, the function and its
length; one of 120 passes; a long table literal (inside a function or at namespace
scope) passes; braces in comments, strings, character literals and raw strings do not
move a brace count; member functions in class bodies, constructors after their
initialiser list and operators are measured, and a lambda counts inside its function.

    check_function_length_test.py SOURCE_DIR
"""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.abspath(sys.argv.pop(1) if len(sys.argv) > 1 else
                       os.path.join(os.path.dirname(__file__), "..", ".."))
CHECKER = os.path.join(ROOT, "scripts", "check-function-length")


def body(n_lines, statement="  x += 1;"):
    """The lines strictly between the braces of a function of n_lines lines."""
    return [statement] * (n_lines - 2)


def function(name, n_lines, signature=None, inner=None):
    sig = signature or f"int {name}(int x)"
    lines = inner if inner is not None else body(n_lines)
    assert len(lines) == n_lines - 2
    return [sig + " {"] + lines + ["}"]


class PlantedFunctions(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="sitfly-fnlen-")
        os.makedirs(os.path.join(self.tmp, "src", "stage"))

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def write(self, name, lines):
        with open(os.path.join(self.tmp, "src", "stage", name), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")

    def run_checker(self):
        p = subprocess.run([sys.executable, CHECKER, "--root", self.tmp],
                           capture_output=True, text=True)
        return p.returncode, p.stdout, p.stderr

    def test_121_lines_fail_and_120_pass(self):
        self.write("a.cpp", ["#include <cmath>", "namespace sitfly {", ""]
                   + function("long_one", 121) + [""] + function("fits", 120) + ["}"])
        rc, out, err = self.run_checker()
        self.assertEqual(rc, 1, out + err)
        self.assertEqual(out, "src/stage/a.cpp:4: long_one is 121 lines (limit 120)\n")
        self.write("a.cpp", function("fits", 120))
        rc, out, err = self.run_checker()
        self.assertEqual(rc, 0, out + err)

    def test_a_long_table_literal_passes(self):
        table = ["  static const std::array<Row, 300> rows = {{"] + \
                [f"      {{{i}, {i * 2}.5, \"r{i}\"}}," for i in range(300)] + ["  }};"]
        inner = table + body(20)
        self.write("t.cpp", function("table", len(inner) + 2, "const Row& table(int x)", inner)
                   + ["const std::vector<double> kValues{"] + ["    1.0,"] * 200 + ["};"])
        rc, out, err = self.run_checker()
        self.assertEqual(rc, 0, out + err)
        # ... while the same length of statements fails.
        self.write("t.cpp", function("table", len(inner) + 2, "const Row& table(int x)"))
        rc, out, err = self.run_checker()
        self.assertEqual(rc, 1, out + err)
        self.assertIn("table is 322 lines", out)

    def test_braces_in_comments_and_literals_do_not_count(self):
        tricky = [
            "  // } a closing brace in a line comment",
            "  /* } { } */",
            '  const char* s = "}\\"}";',
            "  char c = '}';",
            "  char q = '\\'';",
            "  char d = '\"';",
            '  const char* r = R"x(})" }  )x";',
            '  auto w = u8R"(})";',
            "  long big = 1'000'000;",
            "  char e = u8'}';",
        ]
        inner = tricky + body(120 - len(tricky))
        self.write("s.cpp", function("tricky", 120, None, inner))
        rc, out, err = self.run_checker()
        self.assertEqual(rc, 0, out + err)
        inner = tricky + body(121 - len(tricky))
        self.write("s.cpp", function("tricky", 121, None, inner)
                   + function("after", 121, "void after()"))
        rc, out, err = self.run_checker()
        self.assertEqual(rc, 1, out + err)
        self.assertIn("src/stage/s.cpp:1: tricky is 121 lines", out)
        self.assertIn("src/stage/s.cpp:122: after is 121 lines", out)

    def test_members_constructors_operators_and_lambdas(self):
        lambda_inside = ["  auto f = [&](int y) {"] + body(100, "    y += 1;") + ["  };"] + \
                        body(21)
        lines = (["namespace sitfly::stage {", "struct Thing {",
                  "  Thing(int a, int b) : a_(a), b_{b}, c_{} {"] + body(121) + ["  }",
                  "  double operator()(double x) const {"] + body(121) + ["  }",
                  "  [[nodiscard]] int member(int x) const noexcept {"] + body(121) + ["  }",
                  "  int a_;", "  int b_;", "  int c_;", "};"]
                 + function("with_lambda", 121, "auto with_lambda() -> int", lambda_inside)
                 + function("Thing::out_of_class", 121, "int Thing::out_of_class(int x) const")
                 + ["}  // namespace sitfly::stage"])
        self.write("m.hpp", lines)
        rc, out, err = self.run_checker()
        self.assertEqual(rc, 1, out + err)
        self.assertEqual(out.splitlines(), [
            "src/stage/m.hpp:3: Thing::Thing is 121 lines (limit 120)",
            "src/stage/m.hpp:124: Thing::operator() is 121 lines (limit 120)",
            "src/stage/m.hpp:245: Thing::member is 121 lines (limit 120)",
            "src/stage/m.hpp:370: with_lambda is 121 lines (limit 120)",
            "src/stage/m.hpp:491: Thing::out_of_class is 121 lines (limit 120)",
        ])
        self.assertIn("5 function(s) over 120 lines", err)

    def test_a_namespace_scope_lambda_is_measured(self):
        self.write("l.cpp", ["const auto kStep = [](double x) {"] + body(121) + ["};"])
        rc, out, err = self.run_checker()
        self.assertEqual(rc, 1, out + err)
        self.assertIn("src/stage/l.cpp:1: kStep is 121 lines", out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
