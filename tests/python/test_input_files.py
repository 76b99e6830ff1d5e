"""Files a user may hand the readers by mistake, and CSV quirks of real logs: each gets a clear
error naming the file (or is read as meant), never a hang, a read without end or a silent
misreading."""

import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from twowheel._files import unreadable_reason
from twowheel.friction import FrictionDataError, load_friction_data


def test_a_regular_file_has_no_reason_and_others_name_their_kind(tmp_path):
    regular = tmp_path / "log.csv"
    regular.write_text("velocity,torque\n1,2\n")
    assert unreadable_reason(regular, 1 << 20) is None
    assert unreadable_reason(tmp_path, 1 << 20) == "not a regular file (a directory)"
    assert unreadable_reason(tmp_path / "missing.csv", 1 << 20) == "no such file"
    assert unreadable_reason(regular, 4) == f"{regular.stat().st_size} bytes, more than the 4 bytes this reader accepts"
    if os.path.exists("/dev/zero"):
        assert unreadable_reason("/dev/zero", 1 << 20) == "not a regular file (a character device)"


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no named pipes on this system")
def test_a_named_pipe_is_refused_without_blocking(tmp_path):
    # Run in a subprocess with a timeout: a reader that opened the pipe would block forever.
    fifo = tmp_path / "log.csv"
    os.mkfifo(fifo)
    code = textwrap.dedent(
        f"""
        from twowheel.friction import FrictionDataError, load_friction_data
        try:
            load_friction_data({str(fifo)!r})
        except FrictionDataError as error:
            print(error)
        """
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"{fifo}: not a regular file (a named pipe)"


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="no /dev/zero")
def test_an_endless_device_is_refused_before_it_is_read():
    with pytest.raises(FrictionDataError, match=r"^/dev/zero: not a regular file \(a character device\)$"):
        load_friction_data("/dev/zero")


def test_a_byte_order_mark_is_not_part_of_the_first_column_name(tmp_path):
    path = tmp_path / "export.csv"
    path.write_bytes("\ufeffvelocity,torque\n1.0,2.0\n-1.0,-2.5\n".encode("utf-8"))
    data = load_friction_data(path)
    np.testing.assert_array_equal(data.velocity, [1.0, -1.0])
    np.testing.assert_array_equal(data.torque, [2.0, -2.5])


@pytest.mark.parametrize("text", ["1_0", "0x10", "1,5", "--1", "1e", "١"])
def test_numbers_python_would_take_or_misread_are_rejected(tmp_path, text):
    path = tmp_path / "log.csv"
    path.write_text(f'velocity,torque\n1,2\n"{text}",3\n', encoding="utf-8")
    with pytest.raises(FrictionDataError, match=r"line 3: column 'velocity': not a number: "):
        load_friction_data(path)


@pytest.mark.parametrize("text", ["inf", "-Infinity", " nan "])
def test_non_finite_spellings_are_named_as_such(tmp_path, text):
    path = tmp_path / "log.csv"
    path.write_text(f"velocity,torque\n1,2\n{text},3\n")
    with pytest.raises(FrictionDataError, match=r"line 3: column 'velocity': .* is not a finite number"):
        load_friction_data(path)


@pytest.mark.parametrize("text, value", [("1.5", 1.5), ("-.5", -0.5), ("+2e-3", 2e-3), (" 7 ", 7.0), ("3.", 3.0)])
def test_plain_decimals_are_read(tmp_path, text, value):
    path = tmp_path / "log.csv"
    path.write_text(f'velocity,torque\n"{text}",1\n')
    assert load_friction_data(path).velocity[0] == value


def test_a_repeated_column_is_an_error_not_a_silent_choice(tmp_path):
    path = tmp_path / "log.csv"
    path.write_text("velocity,torque,Velocity\n1,2,3\n")
    with pytest.raises(FrictionDataError, match=r"log.csv, line 1: column 'velocity' appears more than once"):
        load_friction_data(path)
    # A repeated column the reader does not use is left alone.
    path.write_text("velocity,torque,note,note\n1,2,a,b\n")
    assert load_friction_data(path).velocity[0] == 1.0
