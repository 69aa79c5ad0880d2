"""The FMU's variable table: one list from which config.h and both modelDescription.xml are made.

Each value reference, unit, start value and the GUID exist once, here.
"""

import hashlib
import math
from dataclasses import dataclass
from xml.sax.saxutils import escape

from swimgeom.derivation.parameters import PARAMETERS, TOLERANCE_RANGE

MODEL_NAME = "ThreeLinkSwimmer"


@dataclass(frozen=True)
class Variable:
    name: str
    type: str  # "Real" or "Integer"
    causality: str  # parameter | input | output
    start: float | int | None
    unit: str
    description: str
    minimum: float | None = None
    maximum: float | None = None
    derivative: str | None = None  # for der(·) variables: the state it is the derivative of


def _p(name, start, unit, description, type_="Real", minimum=None, maximum=None):
    return Variable(name, type_, "parameter", start, unit, description, minimum, maximum)


def _o(name, unit, description):
    return Variable(name, "Real", "output", None, unit, description)


VARIABLES: tuple[Variable, ...] = (
    _p(
        "regime",
        1,
        "",
        "1 = low Reynolds number (resistive force theory), 2 = high Reynolds number (ideal fluid, "
        "each link alone), 3 = high Reynolds number, links coupled through the 2D potential flow "
        "(tabulated for the built design: aspect_ratio, joint_gap), 4 = low Reynolds number, "
        "prolate-spheroid links coupled through 3D Stokes flow (tabulated for the built design: "
        "spheroid_aspect_ratio, joint_gap)",
        "Integer",
        1,
        4,
    ),
    _p(
        "added_mass",
        1,
        "",
        "regime 2 rotational added mass: 1 = as printed in the paper rho(a^2-b^2)^2, 2 = potential flow rho*pi*(a^2-b^2)^2/8 (regime 3 solves the flow)",
        "Integer",
        1,
        2,
    ),
    _p(
        "gait",
        1,
        "",
        "shape drive: 0 = external (inputs alpha1_dot, alpha2_dot), 1 = Purcell square, 2 = ellipse",
        "Integer",
        0,
        2,
    ),
    _p("length", 1.0, "m", "total swimmer length"),
    _p(
        "link_ratio",
        1.0,
        "1",
        "regimes 1, 2: outer / middle link length ratio at fixed total length (regimes 3, 4 are "
        "tabulated for equal links, 1)",
    ),
    _p("drag_ratio", 2.0, "1", "low Re: lateral / longitudinal drag ratio r"),
    _p("aspect_ratio", 10.0, "1", "high Re: semi-axes ratio a/b of each elliptical link"),
    _p(
        "spheroid_aspect_ratio",
        20.0,
        "1",
        "regime 4: semi-axes ratio a/b of each prolate-spheroid link",
    ),
    _p("fluid_density", 1.0, "kg/m2", "high Re: fluid density (links at the same density)"),
    _p(
        "joint_gap",
        0.1,
        "1",
        "regimes 3, 4: tip-to-tip gap of neighbouring links when straight, in link half-lengths "
        "(regimes 1, 2: the paper's links touch, gap 0; this parameter is not used)",
    ),
    _p(
        "alpha1_start",
        0.0,
        "rad",
        "initial joint angle alpha1 (gait 0 only; built-in gaits start on their curve)",
    ),
    _p("alpha2_start", 0.0, "rad", "initial joint angle alpha2 (gait 0 only)"),
    _p("x_start", 0.0, "m", "initial x of the middle-link frame in the world"),
    _p("y_start", 0.0, "m", "initial y of the middle-link frame in the world"),
    _p("theta_start", 0.0, "rad", "initial orientation of the middle link in the world"),
    _p(
        "gait_amplitude",
        1.0,
        "rad",
        "Purcell square half-width a: clockwise (a,a) -> (a,-a) -> (-a,-a) -> (-a,a)",
    ),
    _p("gait_period", 1.0, "s", "period of the built-in gait"),
    _p("ellipse_amplitude1", 1.0, "rad", "ellipse gait: alpha1 = A1 cos(2 pi t / T)"),
    _p("ellipse_amplitude2", 1.0, "rad", "ellipse gait: alpha2 = A2 cos(2 pi t / T - phase)"),
    _p(
        "ellipse_phase",
        -1.5707963267948966,
        "rad",
        "ellipse gait phase of alpha2; -pi/2 makes the loop clockwise (forward swimming)",
    ),
    _p(
        "tolerance",
        1e-10,
        "",
        "local error tolerance per unit of 1 + |pose| of the adaptive sixth-order Magnus (SE(2)) "
        "integrator inside doStep",
    ),
    Variable("alpha1_dot", "Real", "input", 0.0, "rad/s", "shape velocity of joint 1 (gait 0)"),
    Variable("alpha2_dot", "Real", "input", 0.0, "rad/s", "shape velocity of joint 2 (gait 0)"),
    _o("x", "m", "x of the middle-link frame in the world"),
    _o("y", "m", "y of the middle-link frame in the world"),
    _o("theta", "rad", "orientation of the middle link in the world"),
    _o("alpha1", "rad", "joint angle alpha1 (link 1 at -alpha1 relative to the middle link)"),
    _o("alpha2", "rad", "joint angle alpha2 (link 3 at +alpha2)"),
    _o("xi_x", "m/s", "longitudinal body velocity of the middle link, xi = -A(r) rdot"),
    _o("xi_y", "m/s", "lateral body velocity of the middle link"),
    _o("xi_theta", "rad/s", "rotational body velocity"),
    _o("x_opt", "m", "x of the optimized frame (paper section 5) in the world"),
    _o("y_opt", "m", "y of the optimized frame in the world"),
    _o("theta_opt", "rad", "orientation of the optimized frame in the world"),
    # model exchange: the continuous states are alpha1, alpha2, x, y, theta (in this order)
    *(
        Variable(f"der({s})", "Real", "local", None, unit, f"time derivative of {s}", derivative=s)
        for s, unit in (
            ("alpha1", "rad/s"),
            ("alpha2", "rad/s"),
            ("x", "m/s"),
            ("y", "m/s"),
            ("theta", "rad/s"),
        )
    ),
)
STATES = ("alpha1", "alpha2", "x", "y", "theta")


#: value references, explicit and stable: a new variable takes a new number, none is reused or
#: renumbered when the table is reordered (0 is the FMI 3 time)
VALUE_REFERENCES = {
    "regime": 1,
    "added_mass": 2,
    "gait": 3,
    "length": 4,
    "drag_ratio": 5,
    "aspect_ratio": 6,
    "fluid_density": 7,
    "alpha1_start": 8,
    "alpha2_start": 9,
    "x_start": 10,
    "y_start": 11,
    "theta_start": 12,
    "gait_amplitude": 13,
    "gait_period": 14,
    "ellipse_amplitude1": 15,
    "ellipse_amplitude2": 16,
    "ellipse_phase": 17,
    "tolerance": 18,
    "alpha1_dot": 19,
    "alpha2_dot": 20,
    "x": 21,
    "y": 22,
    "theta": 23,
    "alpha1": 24,
    "alpha2": 25,
    "xi_x": 26,
    "xi_y": 27,
    "xi_theta": 28,
    "x_opt": 29,
    "y_opt": 30,
    "theta_opt": 31,
    "der(alpha1)": 32,
    "der(alpha2)": 33,
    "der(x)": 34,
    "der(y)": 35,
    "der(theta)": 36,
    "joint_gap": 37,
    "spheroid_aspect_ratio": 38,
    "link_ratio": 39,
}
if (
    set(VALUE_REFERENCES) != {v.name for v in VARIABLES}
    or len(set(VALUE_REFERENCES.values())) != len(VALUE_REFERENCES)
    or 0 in VALUE_REFERENCES.values()
):
    raise RuntimeError("fmu/variables.py: every variable needs its own value reference ≥ 1")


def value_reference(v: Variable) -> int:
    return VALUE_REFERENCES[v.name]


def by_name(name: str) -> Variable:
    return next(v for v in VARIABLES if v.name == name)


def c_name(v: Variable) -> str:
    """The variable's C identifier: der(x) → der_x."""
    return v.name.replace("(", "_").replace(")", "")


def start_value(v: Variable, starts: dict[str, float]) -> float | int | None:
    """The start value of a variable, as overridden by the build (``starts``, by name)."""
    return starts.get(v.name, v.start)


def check_starts(starts: dict[str, float]) -> None:
    names = {v.name for v in VARIABLES if v.causality == "parameter" and v.type == "Real"}
    unknown = sorted(set(starts) - names)
    if unknown:
        raise ValueError(f"no Real parameter {unknown[0]!r} to set a start value for")


def guid(payload: str) -> str:
    """A GUID fixed by the variable table and the generated model code it is built with."""
    h = hashlib.sha256(payload.encode()).hexdigest()
    return "{" + f"{h[:8]}-{h[8:12]}-{h[12:16]}-{h[16:20]}-{h[20:32]}" + "}"


def config_h(guid_text: str, starts: dict[str, float]) -> str:
    """The C view of the table: identity, value references, and X-macro lists for get/set."""
    check_starts(starts)
    lines = [
        "/* Generated by swimgeom.fmu.variables from the variable table; do not edit. */",
        "#ifndef SWIMGEOM_FMU_CONFIG_H",
        "#define SWIMGEOM_FMU_CONFIG_H",
        f"#define MODEL_IDENTIFIER {MODEL_NAME}",
        f'#define MODEL_GUID "{guid_text}"',
        "",
        "typedef enum {",
        "    vr_time = 0, /* the independent variable (FMI 3) */",
        *[f"    vr_{c_name(v)} = {value_reference(v)}," for v in VARIABLES],
        "} ValueReference;",
        "",
    ]
    for kind, ctype in (("Real", "REAL"), ("Integer", "INTEGER")):
        for causality in ("parameter", "input", "output"):
            vs = [v for v in VARIABLES if v.type == kind and v.causality == causality]
            body = " ".join(f"X({v.name})" for v in vs)
            lines.append(f"#define SWIMGEOM_{ctype}_{causality.upper()}S(X) {body}")
    lines.append(
        "#define SWIMGEOM_PARAMETER_SPANS(X) "
        + " ".join(f"X({n}, {m!r}, {lo!r}, {hi!r})" for n, (m, lo, hi) in parameter_spans().items())
    )
    lines += [
        f"#define SWIMGEOM_TOLERANCE_MIN {TOLERANCE_RANGE[0]!r}",
        f"#define SWIMGEOM_TOLERANCE_MAX {TOLERANCE_RANGE[1]!r}",
    ]
    initial = [v for v in VARIABLES if v.causality in ("parameter", "input")]
    lines.append(
        "#define SWIMGEOM_START_VALUES(X) "
        + " ".join(f"X({v.name}, {float(start_value(v, starts))!r})" for v in initial)
    )
    lines += ["", "#endif", ""]
    return "\n".join(lines)


def parameter_spans() -> dict[str, tuple[float, float, float]]:
    """(exclusive minimum, inclusive low, inclusive high) of each FMU parameter that is also a
    Python model parameter, from swimgeom.derivation.parameters: one source for the Python
    checks, the FMU's checks and the model description's min/max."""

    table = {
        **PARAMETERS["low_re"],
        **PARAMETERS["high_re"],
        "spheroid_aspect_ratio": PARAMETERS["low_re"]["aspect_ratio"],
    }

    def exclusive(p) -> float:  # no exclusive bound: the span's own low end decides
        return float(p.minimum) if p.minimum is not None else -1.7976931348623157e308

    return {
        v.name: (exclusive(table[v.name]), *(float(x) for x in table[v.name].span))
        for v in VARIABLES
        if v.causality == "parameter" and v.type == "Real" and v.name in table
    }


def bounds(v: Variable) -> tuple[float | None, float | None]:
    """The model description's inclusive (min, max) of a variable."""
    spans = parameter_spans()
    if v.name in spans:
        exclusive, lo, hi = spans[v.name]
        return (lo if lo > exclusive else math.nextafter(exclusive, math.inf)), hi
    if v.name == "tolerance":
        return TOLERANCE_RANGE[0], math.nextafter(TOLERANCE_RANGE[1], 0.0)
    return v.minimum, v.maximum


def _units() -> list[str]:
    base = {
        "m": 'm="1"',
        "rad": 'rad="1"',
        "s": 's="1"',
        "rad/s": 'rad="1" s="-1"',
        "m/s": 'm="1" s="-1"',
        "kg/m2": 'kg="1" m="-2"',
    }
    used = sorted({v.unit for v in VARIABLES if v.unit and v.unit != "1"})
    out = ["  <UnitDefinitions>"]
    for u in used:
        out.append(f'    <Unit name="{u}"><BaseUnit {base[u]}/></Unit>')
    out.append("  </UnitDefinitions>")
    return out


def _attrs(v: Variable, starts: dict[str, float]) -> str:
    a = []
    start = start_value(v, starts)
    if v.unit and v.unit != "1":
        a.append(f'unit="{v.unit}"')
    low, high = bounds(v)
    if low is not None:
        a.append(f'min="{low!r}"' if v.type == "Real" else f'min="{int(low)}"')
    if high is not None:
        a.append(f'max="{high!r}"' if v.type == "Real" else f'max="{int(high)}"')
    if start is not None:
        a.append(f'start="{start!r}"' if v.type == "Real" else f'start="{int(start)}"')
    if v.derivative is not None:
        a.append(f'derivative="{value_reference(by_name(v.derivative))}"')
    return " ".join(a)


def _timing(v: Variable) -> tuple[str, str]:
    """variability and the initial attribute (with its leading space, or empty) of a variable."""
    if v.causality == "parameter":
        return "fixed", ' initial="exact"'
    return "continuous", ' initial="calculated"' if v.causality in ("output", "local") else ""


def _log_categories() -> list[str]:
    return [
        "  <LogCategories>",
        '    <Category name="logEvents" description="informational messages"/>',
        '    <Category name="logStatusWarning" description="warnings: outputs that are not available"/>',
        '    <Category name="logStatusError" description="errors: invalid parameters, inputs, call order"/>',
        "  </LogCategories>",
    ]


#: what each output and state derivative depends on directly: inputs and (model exchange)
#: continuous states, by name
_SHAPE_RATE = ("alpha1_dot", "alpha2_dot")
DEPENDENCIES = {
    **{s: (s,) for s in STATES},
    **{n: ("alpha1", "alpha2", *_SHAPE_RATE) for n in ("xi_x", "xi_y", "xi_theta")},
    **{n: STATES for n in ("x_opt", "y_opt", "theta_opt")},
    "der(alpha1)": _SHAPE_RATE,
    "der(alpha2)": _SHAPE_RATE,
    "der(x)": ("alpha1", "alpha2", "theta", *_SHAPE_RATE),
    "der(y)": ("alpha1", "alpha2", "theta", *_SHAPE_RATE),
    "der(theta)": ("alpha1", "alpha2", *_SHAPE_RATE),
}


def fmi2_index(v: Variable) -> int:
    """FMI 2 ModelStructure index: the 1-based position among the ScalarVariables."""
    return VARIABLES.index(v) + 1


def _dependencies(v: Variable, ref=fmi2_index) -> str:
    """dependencies and dependenciesKind attributes (FMI 2 indices, or ``ref`` of FMI 3)."""
    deps = [ref(by_name(n)) for n in DEPENDENCIES[v.name]]
    return (
        f'dependencies="{" ".join(map(str, deps))}" '
        f'dependenciesKind="{" ".join(["dependent"] * len(deps))}"'
    )


def _fmi2_unknown(v: Variable) -> str:
    return f'      <Unknown index="{fmi2_index(v)}" {_dependencies(v)}/>'


def model_description_fmi2(
    guid_text: str, documentation: str, sources: list[str], starts: dict[str, float]
) -> str:
    """Co-simulation and model exchange (states alpha1, alpha2, x, y, theta; time events)."""
    check_starts(starts)
    files = [
        "    <SourceFiles>",
        *[f'      <File name="{s}"/>' for s in sources],
        "    </SourceFiles>",
    ]
    common = 'canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"'
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<fmiModelDescription fmiVersion="2.0" modelName="{MODEL_NAME}" guid="{guid_text}"',
        f'  description="{escape(documentation)}" generationTool="swimgeom" variableNamingConvention="structured" numberOfEventIndicators="0">',
        f'  <ModelExchange modelIdentifier="{MODEL_NAME}" completedIntegratorStepNotNeeded="true" {common}>',
        *files,
        "  </ModelExchange>",
        f'  <CoSimulation modelIdentifier="{MODEL_NAME}" canHandleVariableCommunicationStepSize="true" {common}>',
        *files,
        "  </CoSimulation>",
        *_units(),
        *_log_categories(),
        '  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>',
        "  <ModelVariables>",
    ]
    for i, v in enumerate(VARIABLES, 1):
        variability, initial = _timing(v)
        out.append(f"    <!-- index {i} -->")
        out.append(
            f'    <ScalarVariable name="{v.name}" valueReference="{value_reference(v)}" description="{escape(v.description)}" '
            f'causality="{v.causality}" variability="{variability}"{initial}>'
        )
        out.append(f"      <{v.type} {_attrs(v, starts)}/>")
        out.append("    </ScalarVariable>")
    out.append("  </ModelVariables>")
    derivatives = [v for v in VARIABLES if v.derivative is not None]
    out += [
        "  <ModelStructure>",
        "    <Outputs>",
        *[_fmi2_unknown(v) for v in VARIABLES if v.causality == "output"],
        "    </Outputs>",
        "    <Derivatives>",
        *[_fmi2_unknown(v) for v in derivatives],
        "    </Derivatives>",
        "    <InitialUnknowns>",
        *[
            f'      <Unknown index="{fmi2_index(v)}"/>'
            for v in VARIABLES
            if v.causality == "output" or v.derivative is not None
        ],
        "    </InitialUnknowns>",
        "  </ModelStructure>",
        "</fmiModelDescription>",
    ]
    return "\n".join(out) + "\n"


def model_description_fmi3(guid_text: str, documentation: str, starts: dict[str, float]) -> str:
    """Co-simulation and model exchange (states alpha1, alpha2, x, y, theta; time events)."""
    check_starts(starts)
    state = 'canGetAndSetFMUState="true" canSerializeFMUState="true"'
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<fmiModelDescription fmiVersion="3.0" modelName="{MODEL_NAME}" instantiationToken="{guid_text}"',
        f'  description="{escape(documentation)}" generationTool="swimgeom" variableNamingConvention="structured">',
        f'  <ModelExchange modelIdentifier="{MODEL_NAME}" needsCompletedIntegratorStep="false" {state}/>',
        f'  <CoSimulation modelIdentifier="{MODEL_NAME}" canHandleVariableCommunicationStepSize="true" {state} providesIntermediateUpdate="false" hasEventMode="false"/>',
        *_units(),
        *_log_categories(),
        '  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>',
        "  <ModelVariables>",
        '    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s" description="simulation time"/>',
    ]
    for v in VARIABLES:
        variability, initial = _timing(v)
        tag = "Float64" if v.type == "Real" else "Int32"
        out.append(
            f'    <{tag} name="{v.name}" valueReference="{value_reference(v)}" description="{escape(v.description)}" '
            f'causality="{v.causality}" variability="{variability}"{initial} {_attrs(v, starts)}/>'
        )
    out.append("  </ModelVariables>")
    out.append("  <ModelStructure>")
    for element, vs in (
        ("Output", [v for v in VARIABLES if v.causality == "output"]),
        ("ContinuousStateDerivative", [v for v in VARIABLES if v.derivative is not None]),
    ):
        for v in vs:
            out.append(
                f'    <{element} valueReference="{value_reference(v)}" {_dependencies(v, value_reference)}/>'
            )
    for v in VARIABLES:
        if v.causality == "output" or v.derivative is not None:
            out.append(f'    <InitialUnknown valueReference="{value_reference(v)}"/>')
    out.append("  </ModelStructure>")
    out.append("</fmiModelDescription>")
    return "\n".join(out) + "\n"


def build_description_fmi3(sources: list[str]) -> str:
    files = "\n".join(f'      <SourceFile name="{s}"/>' for s in sources)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiBuildDescription fmiVersion="3.0">
  <BuildConfiguration modelIdentifier="{MODEL_NAME}">
    <SourceFileSet language="C99">
{files}
    </SourceFileSet>
    <Library name="m"/>
  </BuildConfiguration>
</fmiBuildDescription>
"""
