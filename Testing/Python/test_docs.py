"""The documentation is current: docs/cli.md is what the CLI's --help says,
and every file the README links to exists."""
import os
import re
import sys
import unittest

from toporoot_testing import cli, run_tests

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import cli_reference  # noqa: E402


class DocsTest(unittest.TestCase):
    def test_cli_reference_is_current(self):
        with open(os.path.join(ROOT, "docs", "cli.md")) as f:
            written = f.read()
        self.assertEqual(written, cli_reference.reference(cli()),
                         "docs/cli.md is out of date: run scripts/cli_reference.py")

    def test_readme_links_exist(self):
        with open(os.path.join(ROOT, "README.md")) as f:
            readme = f.read()
        links = re.findall(r"\]\(([^)#]+)\)", readme)
        self.assertGreaterEqual(len(links), 7)
        for link in links:
            self.assertTrue(os.path.exists(os.path.join(ROOT, link)), link)


if __name__ == "__main__":
    run_tests()
