//! A model as an FMI 3.0 FMU: the table of its variables (one table, which the description
//! and the binary's C interface both read by value reference), `modelDescription.xml`, and
//! the archive. The binary itself is the `launcher-fmu` crate's library.

use std::fmt::Write as _;
use std::io::Write as _;

use crate::case::ModelCase;
use crate::error::Error;
use crate::launch::exchange::Events;
use crate::model::ModelInfo;

/// What a variable of the FMU is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Role {
    /// Time [s].
    Time,
    /// State x_i: the coordinates, then their rates.
    State(usize),
    /// dx_i/dt.
    Derivative(usize),
    /// A model parameter, by index.
    Parameter(usize),
    /// The factor on the case's thrust history.
    ThrustScale,
    /// Whether the thrust input drives the launch (else the case's thrust history).
    UseThrustInput,
    /// The thrust input [N].
    ThrustInput,
    /// The thrust acting [N].
    Thrust,
    /// An output of the model, then its loads, by index.
    Output(usize),
    /// An event indicator, by index.
    Indicator(usize),
    /// An event's time or value, by index into [`EVENT_OUTPUTS`].
    Event(usize),
}

/// One of the launch's events as an output: its name, unit, description and where the
/// exchange keeps it.
pub struct EventOutput {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    pub read: fn(&Events) -> Option<f64>,
}

/// The launch's events as outputs: -1 until they happen.
pub const EVENT_OUTPUTS: &[EventOutput] = &[
    EventOutput {
        name: "release_time",
        unit: "s",
        description: "time of release, -1 before it",
        read: |e| e.release_time_s,
    },
    EventOutput {
        name: "exit_time",
        unit: "s",
        description: "time the rocket leaves the ramp, -1 before it",
        read: |e| e.exit_time_s,
    },
    EventOutput {
        name: "exit_speed",
        unit: "m/s",
        description: "the rocket's speed along the ramp at the exit, -1 before it",
        read: |e| e.exit_speed_m_s,
    },
    EventOutput {
        name: "lift_off_time",
        unit: "s",
        description: "the first time a support's compression reached zero, -1 if none has",
        read: |e| e.lift_off_time_s,
    },
];

/// One variable.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub unit: String,
    pub role: Role,
    /// Its start value (parameters, inputs, states at rest).
    pub start: Option<f64>,
}

/// The variables of a model's FMU, in value-reference order (the value reference is the
/// index). `rest` is the resting state x0; `indicators` the event indicators' names.
pub fn variables(
    info: &ModelInfo,
    case: &ModelCase,
    rest: &[f64],
    indicators: &[String],
) -> Vec<Variable> {
    let n = info.coordinates.len();
    let var = |name: String, description: String, unit: &str, role, start| Variable {
        name,
        description,
        unit: unit.to_string(),
        role,
        start,
    };
    let mut v = vec![var(
        "time".into(),
        "time from ignition".into(),
        "s",
        Role::Time,
        Some(0.0),
    )];
    for (i, c) in info.coordinates.iter().enumerate() {
        v.push(var(
            c.key.into(),
            c.description.into(),
            c.unit,
            Role::State(i),
            Some(rest[i]),
        ));
    }
    for (i, c) in info.coordinates.iter().enumerate() {
        let unit = format!("{}/s", c.unit);
        v.push(var(
            format!("d{}", c.key),
            format!("rate of {}", c.description),
            &unit,
            Role::State(n + i),
            Some(0.0),
        ));
    }
    for (i, c) in info.coordinates.iter().enumerate() {
        let unit = format!("{}/s", c.unit);
        v.push(var(
            format!("der({})", c.key),
            format!("derivative of {}", c.key),
            &unit,
            Role::Derivative(i),
            None,
        ));
    }
    for (i, c) in info.coordinates.iter().enumerate() {
        let unit = format!("{}/s2", c.unit);
        v.push(var(
            format!("der(d{})", c.key),
            format!("derivative of d{}", c.key),
            &unit,
            Role::Derivative(n + i),
            None,
        ));
    }
    for (k, p) in info.parameters.iter().enumerate() {
        v.push(var(
            p.key.into(),
            p.description.into(),
            p.unit,
            Role::Parameter(k),
            Some(case.resolved.parameters[k]),
        ));
    }
    v.push(var(
        "thrust_scale".into(),
        "factor on the case's thrust history".into(),
        "1",
        Role::ThrustScale,
        Some(case.resolved.thrust_scale),
    ));
    v.push(var(
        "use_thrust_input".into(),
        "the thrust input drives the launch (else the case's thrust history times thrust_scale)"
            .into(),
        "",
        Role::UseThrustInput,
        Some(0.0),
    ));
    v.push(var(
        "thrust_input".into(),
        "thrust of the rocket's motor, when use_thrust_input".into(),
        "N",
        Role::ThrustInput,
        Some(0.0),
    ));
    v.push(var(
        "thrust".into(),
        "thrust acting on the rocket".into(),
        "N",
        Role::Thrust,
        None,
    ));
    for (i, o) in info.outputs.iter().enumerate() {
        v.push(var(
            o.key.into(),
            o.description.into(),
            o.unit,
            Role::Output(i),
            None,
        ));
    }
    for (i, o) in info.observed.iter().enumerate() {
        let k = info.outputs.len() + i;
        v.push(var(
            o.key.into(),
            o.description.into(),
            o.unit,
            Role::Output(k),
            None,
        ));
    }
    for (i, name) in indicators.iter().enumerate() {
        v.push(var(
            format!("indicator_{name}"),
            format!("event indicator: {name}, negative once it has happened"),
            "",
            Role::Indicator(i),
            None,
        ));
    }
    for (i, e) in EVENT_OUTPUTS.iter().enumerate() {
        v.push(var(
            e.name.to_string(),
            e.description.to_string(),
            e.unit,
            Role::Event(i),
            None,
        ));
    }
    v
}

/// The instantiation token of a model's FMU: its name and the tool's version.
pub fn token(info: &ModelInfo) -> String {
    format!("{{launcher:{}:{}}}", info.name, env!("CARGO_PKG_VERSION"))
}

/// The model named in a token.
pub fn model_of_token(token: &str) -> Option<&str> {
    token.strip_prefix("{launcher:")?.split(':').next()
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The unit's name as the description declares it (`-` and empty: none).
fn unit_attribute(unit: &str) -> String {
    match unit {
        "" | "-" | "1" => String::new(),
        u => format!(" unit=\"{}\"", escape(u)),
    }
}

/// Which interfaces an FMU offers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interfaces {
    pub model_exchange: bool,
    pub co_simulation: bool,
}

/// `modelDescription.xml` of a model's FMU.
pub fn model_description(
    info: &ModelInfo,
    variables: &[Variable],
    identifier: &str,
    interfaces: Interfaces,
) -> String {
    let mut units: Vec<&str> = variables
        .iter()
        .map(|v| v.unit.as_str())
        .filter(|u| !matches!(*u, "" | "-" | "1"))
        .collect();
    units.sort();
    units.dedup();
    let mut o = String::new();
    let _ = writeln!(o, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        o,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" description=\"{}\" generationTool=\"launcher {}\" instantiationToken=\"{}\" variableNamingConvention=\"flat\">",
        escape(&format!("launcher_{}", info.name)),
        escape(info.title),
        env!("CARGO_PKG_VERSION"),
        escape(&token(info))
    );
    if interfaces.model_exchange {
        let _ = writeln!(
            o,
            "  <ModelExchange modelIdentifier=\"{identifier}\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"true\"/>"
        );
    }
    if interfaces.co_simulation {
        let _ = writeln!(
            o,
            "  <CoSimulation modelIdentifier=\"{identifier}\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivatives=\"true\" canHandleVariableCommunicationStepSize=\"true\" hasEventMode=\"false\"/>"
        );
    }
    let _ = writeln!(o, "  <UnitDefinitions>");
    for u in &units {
        let _ = writeln!(o, "    <Unit name=\"{}\"/>", escape(u));
    }
    let _ = writeln!(o, "  </UnitDefinitions>");
    let _ = writeln!(
        o,
        "  <DefaultExperiment startTime=\"0\" stopTime=\"1\" tolerance=\"1e-10\"/>"
    );
    let _ = writeln!(o, "  <ModelVariables>");
    for (vr, v) in variables.iter().enumerate() {
        let (name, description, unit) = (
            escape(&v.name),
            escape(&v.description),
            unit_attribute(&v.unit),
        );
        let common =
            format!("name=\"{name}\" valueReference=\"{vr}\" description=\"{description}\"");
        let start = |x: f64| format!(" start=\"{x:e}\"");
        let line = match v.role {
            Role::Time => format!("<Float64 {common} causality=\"independent\" variability=\"continuous\"{unit}/>"),
            // The resting state follows the parameters: calculated at initialisation.
            Role::State(_) => format!("<Float64 {common} causality=\"local\" variability=\"continuous\" initial=\"calculated\"{unit}/>"),
            Role::Derivative(i) => {
                let state = variables.iter().position(|w| w.role == Role::State(i)).unwrap_or(0);
                format!("<Float64 {common} causality=\"local\" variability=\"continuous\" initial=\"calculated\" derivative=\"{state}\"{unit}/>")
            }
            Role::Parameter(_) | Role::ThrustScale => format!(
                "<Float64 {common} causality=\"parameter\" variability=\"fixed\"{unit}{}/>",
                start(v.start.unwrap_or(0.0))
            ),
            Role::UseThrustInput => format!("<Boolean {common} causality=\"parameter\" variability=\"fixed\" start=\"false\"/>"),
            Role::ThrustInput => format!("<Float64 {common} causality=\"input\" variability=\"continuous\"{unit} start=\"0\"/>"),
            Role::Thrust | Role::Output(_) => format!("<Float64 {common} causality=\"output\" variability=\"continuous\" initial=\"calculated\"{unit}/>"),
            Role::Indicator(_) => format!("<Float64 {common} causality=\"local\" variability=\"continuous\" initial=\"calculated\"/>"),
            Role::Event(_) => format!("<Float64 {common} causality=\"output\" variability=\"discrete\" initial=\"calculated\"{unit}/>"),
        };
        let _ = writeln!(o, "    {line}");
    }
    let _ = writeln!(o, "  </ModelVariables>");
    let _ = writeln!(o, "  <ModelStructure>");
    let of = |f: &dyn Fn(&Role) -> bool| -> Vec<usize> {
        variables
            .iter()
            .enumerate()
            .filter(|(_, v)| f(&v.role))
            .map(|(vr, _)| vr)
            .collect()
    };
    // What each unknown depends on among the states and the input: an output on the states
    // (the thrust acting on the input), dq/dt on q̇ alone (the identity), dq̇/dt on every state
    // and the input; an event's output only through the events (listed as depending on all).
    let states = of(&|r| matches!(r, Role::State(_)));
    let input = of(&|r| matches!(r, Role::ThrustInput));
    let list = |vrs: &[usize]| {
        vrs.iter()
            .map(|v| v.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    let kinds = |kind: &str, n: usize| vec![kind; n].join(" ");
    let n = info.coordinates.len();
    let mut structure = |element: &str, vr: usize, on: Option<(&[usize], &str)>| {
        let _ = match on {
            Some((on, kind)) => writeln!(
                o,
                "    <{element} valueReference=\"{vr}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>",
                list(on),
                kinds(kind, on.len())
            ),
            None => writeln!(o, "    <{element} valueReference=\"{vr}\"/>"),
        };
    };
    for (vr, v) in variables.iter().enumerate() {
        match v.role {
            Role::Output(_) => structure("Output", vr, Some((&states, "dependent"))),
            Role::Thrust => structure("Output", vr, Some((&input, "constant"))),
            Role::Event(_) => structure("Output", vr, None),
            _ => {}
        }
    }
    let all: Vec<usize> = states.iter().chain(&input).copied().collect();
    for (vr, v) in variables.iter().enumerate() {
        if let Role::Derivative(i) = v.role {
            if i < n {
                let rate = of(&|r| *r == Role::State(n + i));
                structure("ContinuousStateDerivative", vr, Some((&rate, "constant")));
            } else {
                structure("ContinuousStateDerivative", vr, Some((&all, "dependent")));
            }
        }
    }
    for vr in of(&|r| {
        matches!(
            r,
            Role::Thrust | Role::Output(_) | Role::Event(_) | Role::State(_) | Role::Derivative(_)
        )
    }) {
        let _ = writeln!(o, "    <InitialUnknown valueReference=\"{vr}\"/>");
    }
    for vr in of(&|r| matches!(r, Role::Indicator(_))) {
        let _ = writeln!(o, "    <EventIndicator valueReference=\"{vr}\"/>");
    }
    let _ = writeln!(o, "  </ModelStructure>");
    let _ = writeln!(o, "</fmiModelDescription>");
    o
}

/// The FMU archive: the description, the binary for x86_64-linux and the resources.
pub fn archive(
    description: &str,
    identifier: &str,
    binary: &[u8],
    resources: &[(&str, &[u8])],
) -> Result<Vec<u8>, Error> {
    let bad = |e: zip::result::ZipError| Error::usage("out", format!("the FMU archive: {e}"));
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let binary_name = format!("binaries/x86_64-linux/{identifier}.so");
    let mut files: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), description.as_bytes()),
        (binary_name, binary),
    ];
    files.extend(
        resources
            .iter()
            .map(|(n, b)| (format!("resources/{n}"), *b)),
    );
    for (name, bytes) in files {
        zip.start_file(name, options).map_err(bad)?;
        zip.write_all(bytes)
            .map_err(|e| Error::usage("out", format!("the FMU archive: {e}")))?;
    }
    Ok(zip.finish().map_err(bad)?.into_inner())
}
