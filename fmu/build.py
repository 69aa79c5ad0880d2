"""Build ThreeLinkSwimmer.fmu (FMI 2.0) and ThreeLinkSwimmer-fmi3.fmu (FMI 3.0).

Inputs: the generated C of both regimes (``swimgeom codegen``) and the optimized-coordinate
tables of low Re, high Re (paper added mass) and high Re (potential flow). FMI headers come
from the installed fmpy package. Binaries: linux64 with the system C compiler (warnings as
errors, hidden symbols, libc/libm only); win64 with Debian's mingw-w64 when it is installed.
The zip archives are deterministic (sorted entries, fixed timestamps).
"""

import hashlib
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import fmpy

from swimgeom.model.analysis import load_coordinates

from . import variables
from .documentation import index_html
from .tables import beta_tables_h

SRC = Path(__file__).parent / "src"
HEADERS = Path(fmpy.__file__).parent / "c-code"
GENERATED = ("swimgeom_low_re.c", "swimgeom_low_re.h", "swimgeom_high_re.c", "swimgeom_high_re.h")
CFLAGS = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-fvisibility=hidden"]
MINGW = "x86_64-w64-mingw32-gcc"
DESCRIPTION = "Three-link swimmer (Hatton & Choset)"
TABLE_CASES = (("low_re", {}), ("high_re", {}), ("high_re", {"added_mass": "potential_flow"}))


def say(message: str) -> None:
    print(f"[swimgeom fmu] {message}", file=sys.stderr, flush=True)


def _sources(fmi: int) -> list[str]:
    return [
        f"fmi{fmi}.c",
        "instance.c",
        "swimmer.c",
        "beta_table.c",
        "swimgeom_low_re.c",
        "swimgeom_high_re.c",
    ]


def compile_binary(src: Path, fmi: int, out: Path, compiler: str = "cc", extra: tuple = ()) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    cmd = [
        compiler,
        *CFLAGS,
        "-shared",
        f"-I{src}",
        f"-I{HEADERS}",
        *[str(src / s) for s in _sources(fmi)],
    ]
    cmd += ["-o", str(out), *extra, "-lm"]
    subprocess.run(cmd, check=True)


def _zip(folder: Path, target: Path) -> None:
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_suffix(".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for path in sorted(p for p in folder.rglob("*") if p.is_file()):
            info = zipfile.ZipInfo(
                path.relative_to(folder).as_posix(), date_time=(2020, 1, 1, 0, 0, 0)
            )
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            z.writestr(info, path.read_bytes())
    tmp.replace(target)


def build(
    codegen: Path, coordinates: list[Path], out: Path, versions: tuple[int, ...] = (2, 3)
) -> list[Path]:
    tables = [
        load_coordinates(p, regime, params)
        for p, (regime, params) in zip(coordinates, TABLE_CASES, strict=True)
    ]
    generated = {name: (codegen / name).read_text() for name in GENERATED}
    beta = beta_tables_h(tables)
    payload = (
        "".join(generated.values())
        + beta
        + "".join(p.read_text() for p in sorted(SRC.glob("*.[ch]")))
    )
    payload += repr(variables.VARIABLES)
    token = variables.guid(payload)
    docs = index_html(token)
    built = []
    for fmi, name, plat_linux, plat_win in (
        (2, "ThreeLinkSwimmer.fmu", "linux64", "win64"),
        (3, "ThreeLinkSwimmer-fmi3.fmu", "x86_64-linux", "x86_64-windows"),
    ):
        if fmi not in versions:
            continue
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            src = root / "sources"
            src.mkdir()
            for s in [*_sources(fmi), "instance.h", "swimmer.h"]:
                if s not in generated:
                    shutil.copy2(SRC / s, src / s)
            for n, text in generated.items():
                (src / n).write_text(text)
            (src / "beta_tables.h").write_text(beta)
            (src / "config.h").write_text(variables.config_h(token))
            if fmi == 2:
                md = variables.model_description_fmi2(token, DESCRIPTION, _sources(2))
            else:
                md = variables.model_description_fmi3(token, DESCRIPTION)
                (src / "buildDescription.xml").write_text(
                    variables.build_description_fmi3(_sources(3))
                )
            (root / "modelDescription.xml").write_text(md)
            (root / "documentation").mkdir()
            (root / "documentation" / "index.html").write_text(docs)
            compile_binary(
                src,
                fmi,
                root / "binaries" / plat_linux / "ThreeLinkSwimmer.so",
                "cc",
                ("-fPIC",),
            )
            if shutil.which(MINGW):
                compile_binary(
                    src,
                    fmi,
                    root / "binaries" / plat_win / "ThreeLinkSwimmer.dll",
                    MINGW,
                    ("-static-libgcc", "-Wl,--no-insert-timestamp"),
                )
                say(f"FMI {fmi}: built {plat_linux} and {plat_win}")
            else:
                say(
                    f"FMI {fmi}: built {plat_linux}; {MINGW} is not installed, so there is no "
                    f"{plat_win} binary (apt-get install mingw-w64)"
                )
            target = out / name
            _zip(root, target)
            built.append(target)
            say(f"wrote {target} ({hashlib.sha256(target.read_bytes()).hexdigest()[:12]})")
    return built
