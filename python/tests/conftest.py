"""Shared set-up of the Python suite: the tdem binary the results are compared with, the source
tree, and cases small enough to run in a blink."""

import os
import pathlib
import subprocess

import pytest

import tdem

SOURCE_DIR = pathlib.Path(os.environ.get("TDEM_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("TDEM_BINARY", str(SOURCE_DIR / "build/release/tdem"))


def cpp_case(test_file, after):
    """The first raw-string case file (R"(...)") after `after` in a C++ test, so that both suites
    run the very same cases."""
    text = (SOURCE_DIR / "tests/regression" / test_file).read_text()
    start = text.index('R"(', text.index(after)) + 3
    return text[start:text.index(')"', start)]


def edited(text, *changes):
    """`text` with each (old, new) replaced; an `old` that is missing fails at once, so a change to
    the C++ case cannot silently leave the Python suite running another case."""
    for old, new in changes:
        assert old in text, f"the C++ case no longer contains {old!r}"
        text = text.replace(old, new)
    return text


# 30 spheres inserted in a cylinder and let fall for 0.02 s (not yet on the floor), no plots:
# a whole run takes a fraction of a second.
FALLING_BED = cpp_case("ShortRuns.hpp", "kFallingBedCase") + "[output]\nplots = false\n"

# 150 spheres packed, compressed to three pressures and heated (TinyStudyTest's case), softer
# and pressed faster, with a shorter heat stage and no output but the files: every stage and
# output file in about a second (these tests compare the two runs, not the bed's physics).
TINY_STUDY = edited(cpp_case("TinyStudyTest.cpp", "tiny.toml"),
                    ("youngs_modulus = 5.0e8", "youngs_modulus = 1.0e8"),
                    ("kinetic_energy_per_particle = 1.0e-8",
                     "kinetic_energy_per_particle = 1.0e-7"),
                    ("plate_speed = 0.02", "plate_speed = 0.05"),
                    ('duration = "steady"\nmax_duration = 500.0', "duration = 5.0"),
                    ("profile_times = [0.5, 2.0, 5.0, 10.0]", "profile_times = [0.5, 2.0, 5.0]"),
                    ('dir = "out"\nvtk = true', "plots = false"))


def run_binary(*arguments, cwd=None):
    """Runs the tdem binary; returns (exit status, stdout, stderr)."""
    done = subprocess.run([BINARY, *map(str, arguments)], cwd=cwd, capture_output=True,
                          text=True, check=False)
    return done.returncode, done.stdout, done.stderr


@pytest.fixture
def falling_bed(tmp_path):
    """The falling bed's case file, in its own folder."""
    path = tmp_path / "falling.toml"
    path.write_text(FALLING_BED)
    return path


@pytest.fixture(scope="session")
def study(tmp_path_factory):
    """The tiny study run by the binary into cli/ and by tdem.run into py/, once per session."""
    folder = tmp_path_factory.mktemp("tiny-study")
    (folder / "tiny.toml").write_text(TINY_STUDY)
    status, _, err = run_binary("run", "tiny.toml", "-o", "cli", "-q", "-j", "1", cwd=folder)
    assert status == 0, err
    here = os.getcwd()
    os.chdir(folder)  # the same relative case path as the binary's, which the summary names
    try:
        summary = tdem.run(tdem.Case.from_file("tiny.toml"), output="py", threads=1)
    finally:
        os.chdir(here)
    return folder, summary


