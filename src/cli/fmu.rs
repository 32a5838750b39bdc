//! `launcher fmu`: a model as an FMI 3.0 FMU.

use std::process::ExitCode;

use super::args::{FmuArgs, InterfaceArg};
use super::commands::note_unused;
use launcher::error::Error;
use launcher::launch::exchange::system;
use launcher::output::files::{print, read_text, write_atomic};
use launcher::output::fmu::{archive, model_description, variables, Interfaces};

/// The model identifier: the binary's name in the archive and the interface's.
const IDENTIFIER: &str = "launcher_fmu";

/// `fmu`.
pub fn fmu_command(a: FmuArgs) -> Result<ExitCode, Error> {
    let case = a.case.load()?;
    let model = a.model.info()?;
    note_unused(&case, model);
    if a.out.extension().and_then(|e| e.to_str()) != Some("fmu") {
        return Err(Error::usage(
            "--out",
            format!("--out {}: an FMU's file name ends in .fmu", a.out.display()),
        ));
    }
    // The binary is the launcher-fmu crate's library, built beside this program.
    let exe = std::env::current_exe().map_err(|e| Error::usage("fmu", e.to_string()))?;
    let library = exe
        .parent()
        .map(|d| d.join("liblauncher_fmu.so"))
        .filter(|p| p.is_file())
        .ok_or_else(|| {
            Error::usage(
                "fmu",
                format!(
                    "the FMU's binary liblauncher_fmu.so is not beside {}: build it with `cargo build --release -p launcher-fmu`",
                    exe.display()
                ),
            )
        })?;
    let binary = std::fs::read(&library).map_err(|e| Error::File {
        path: library.display().to_string(),
        reason: e.to_string(),
    })?;
    let start = system(&case, model)?;
    let model_case = case.for_model(model)?;
    let table = variables(
        model,
        &model_case,
        &start.snapshot().x,
        &start.indicator_names(),
    );
    let interfaces = Interfaces {
        model_exchange: !matches!(a.interface, InterfaceArg::Cs),
        co_simulation: !matches!(a.interface, InterfaceArg::Me),
    };
    let description = model_description(model, &table, IDENTIFIER, interfaces);
    let launcher_file = case.values.to_toml(&model_case.resolved);
    let thrust = match &a.case.thrust_table {
        Some(p) => Some(read_text(p)?),
        None => None,
    };
    let mut resources: Vec<(&str, &[u8])> = vec![("launcher.toml", launcher_file.as_bytes())];
    if let Some(t) = &thrust {
        resources.push(("thrust.csv", t.as_bytes()));
    }
    let bytes = archive(&description, IDENTIFIER, &binary, &resources)?;
    write_atomic(&a.out, &bytes)?;
    print(&format!(
        "wrote {} ({} model, {} variables, {:.1} MB): {}\n",
        a.out.display(),
        model.name,
        table.len(),
        bytes.len() as f64 / 1e6,
        match a.interface {
            InterfaceArg::Me => "Model Exchange",
            InterfaceArg::Cs => "Co-Simulation",
            InterfaceArg::Both => "Model Exchange and Co-Simulation",
        }
    ))?;
    Ok(ExitCode::SUCCESS)
}
