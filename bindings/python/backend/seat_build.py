"""A PEP 517 / PEP 660 build backend for the pure-Python package `seat`,
standard library only, so pip needs no index to build it (no setuptools
download into the isolated build environment). The version is the one the
ctypes declarations were written for (seat/_abi.py)."""
import base64
import hashlib
import io
import os
import re
import tarfile
import zipfile

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NAME = "seat"


def _version():
    with open(os.path.join(HERE, NAME, "_abi.py")) as f:
        text = f.read()
    parts = [re.search(r"^SEAT_VERSION_%s = (\d+)$" % k, text, re.M).group(1)
             for k in ("MAJOR", "MINOR", "PATCH")]
    return ".".join(parts)


def _metadata():
    return ("Metadata-Version: 2.1\nName: %s\nVersion: %s\n"
            "Summary: Python wrapper of libseat, a personalised seating surface for one body\n"
            "Requires-Python: >=3.7\nRequires-Dist: numpy\n" % (NAME, _version()))


def _package_files():
    root = os.path.join(HERE, NAME)
    return sorted(os.path.join(NAME, f) for f in os.listdir(root) if f.endswith(".py"))


def _record_line(path, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (path, digest, len(data))


def _write_wheel(directory, files):
    """files: [(archive path, bytes)]; adds the dist-info and RECORD."""
    dist = "%s-%s" % (NAME, _version())
    info = dist + ".dist-info"
    files = files + [(info + "/METADATA", _metadata().encode()),
                     (info + "/WHEEL", b"Wheel-Version: 1.0\nGenerator: seat_build\n"
                                       b"Root-Is-Purelib: true\nTag: py3-none-any\n")]
    record = [_record_line(p, d) for p, d in files] + [info + "/RECORD,,"]
    name = dist + "-py3-none-any.whl"
    with zipfile.ZipFile(os.path.join(directory, name), "w", zipfile.ZIP_DEFLATED) as z:
        for path, data in files:
            z.writestr(path, data)
        z.writestr(info + "/RECORD", "\n".join(record) + "\n")
    return name


def _read(path):
    with open(os.path.join(HERE, path), "rb") as f:
        return f.read()


def get_requires_for_build_wheel(config_settings=None):
    return []


get_requires_for_build_sdist = get_requires_for_build_editable = get_requires_for_build_wheel


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    return _write_wheel(wheel_directory, [(p, _read(p)) for p in _package_files()])


def build_editable(wheel_directory, config_settings=None, metadata_directory=None):
    """An editable install: a .pth file that puts this folder on sys.path."""
    return _write_wheel(wheel_directory, [(NAME + ".pth", (HERE + "\n").encode())])


def build_sdist(sdist_directory, config_settings=None):
    dist = "%s-%s" % (NAME, _version())
    paths = ["pyproject.toml", "backend/seat_build.py"] + _package_files()
    name = dist + ".tar.gz"
    with tarfile.open(os.path.join(sdist_directory, name), "w:gz") as tar:
        for path, data in [(p, _read(p)) for p in paths] + [("PKG-INFO", _metadata().encode())]:
            entry = tarfile.TarInfo("%s/%s" % (dist, path))
            entry.size = len(data)
            tar.addfile(entry, io.BytesIO(data))
    return name
