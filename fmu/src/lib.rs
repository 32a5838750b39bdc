//! The FMI 3.0 C interface of the launcher's FMUs (Model Exchange and Co-Simulation), written
//! against the standard's headers (`fmi3FunctionTypes.h`), over the runtime's exchange
//! (`launcher::launch::exchange`): one library for every model, which the instantiation token
//! names. The variables are the runtime's table (`launcher::output::fmu::variables`), indexed
//! by value reference.
//!
//! What the FMU does after the rocket leaves the ramp: it ends the simulation at the exit, in
//! both interfaces (Model Exchange: `terminateSimulation` from the event update at the exit;
//! Co-Simulation: `terminateSimulation` from the step that reaches it, with the exit time as
//! the last successful time), as `launcher simulate` ends the launch there.

#![allow(clippy::missing_safety_doc)]

use std::cell::OnceCell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;

use launcher::case::values::Resolved;
use launcher::case::Case;
use launcher::launch::exchange::{system, Snapshot, System};
use launcher::model::{registry, ModelInfo};
use launcher::output::fmu::{model_of_token, variables, Role, Variable, EVENT_OUTPUTS};

type Status = i32;
const OK: Status = 0;
const WARNING: Status = 1;
const ERROR: Status = 3;

type Log = Option<unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char)>;

/// One instance.
struct Instance {
    info: &'static ModelInfo,
    /// The case the importer has set: the FMU's launcher file, then its parameter values.
    case: Case,
    variables: Vec<Variable>,
    system: Box<dyn System>,
    use_input: bool,
    thrust_input: f64,
    rtol: f64,
    environment: *mut c_void,
    log: Log,
}

/// What an FMU state holds: the exchange's state and the case's values.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
struct Saved {
    snapshot: Snapshot,
    parameters: Vec<(String, f64)>,
    use_input: bool,
    thrust_input: f64,
}

impl Instance {
    fn new(token: &str, resources: Option<PathBuf>) -> Result<Instance, String> {
        let name = model_of_token(token)
            .ok_or_else(|| format!("instantiation token {token:?} is not a launcher FMU's"))?;
        let info = registry::info(name).map_err(|e| e.to_string())?;
        let read = |file: &str| {
            resources
                .as_ref()
                .and_then(|dir| std::fs::read_to_string(dir.join(file)).ok())
        };
        let config = read("launcher.toml");
        let thrust = read("thrust.csv");
        let case = Case::from_texts(
            config.as_deref().map(|t| (t, "resources/launcher.toml")),
            &[],
            thrust.as_deref(),
        )
        .map_err(|e| e.to_string())?;
        let system = system(&case, info).map_err(|e| e.to_string())?;
        let variables = table(info, &case, system.as_ref())?;
        Ok(Instance {
            info,
            case,
            variables,
            system,
            use_input: false,
            thrust_input: 0.0,
            rtol: 1e-10,
            environment: std::ptr::null_mut(),
            log: None,
        })
    }

    fn say(&self, status: Status, message: &str) {
        if let Some(log) = self.log {
            let category = CString::new(if status >= ERROR {
                "logStatusError"
            } else {
                "logStatusWarning"
            })
            .unwrap_or_default();
            let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
            unsafe { log(self.environment, status, category.as_ptr(), text.as_ptr()) };
        }
    }

    fn fail(&self, message: &str) -> Status {
        self.say(ERROR, message);
        ERROR
    }

    /// Start again at rest from the case as set (after a parameter changed).
    fn rebuild(&mut self) -> Result<(), String> {
        self.system = system(&self.case, self.info).map_err(|e| e.to_string())?;
        self.apply_input();
        Ok(())
    }

    fn apply_input(&mut self) {
        let input = self.use_input.then_some(self.thrust_input);
        self.system.set_thrust(input);
    }

    fn set_float(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let v = self
            .variables
            .get(vr as usize)
            .ok_or_else(|| format!("no variable has value reference {vr}"))?
            .clone();
        match v.role {
            Role::Parameter(_) | Role::ThrustScale => {
                self.case = self.case.with(&v.name, value).map_err(|e| e.to_string())?;
                self.rebuild()
            }
            Role::ThrustInput => {
                self.thrust_input = value;
                self.apply_input();
                Ok(())
            }
            Role::State(i) => {
                let s = self.system.snapshot();
                let mut x = s.x;
                x[i] = value;
                self.system.set(s.t, &x);
                Ok(())
            }
            _ => Err(format!("{} cannot be set", v.name)),
        }
    }

    fn save(&self) -> Saved {
        let resolved = self.case.for_model(self.info).map(|c| c.resolved);
        let parameters = resolved
            .map(|r| {
                self.info
                    .parameters
                    .iter()
                    .zip(&r.parameters)
                    .map(|(p, v)| (p.key.to_string(), *v))
                    .chain([("thrust_scale".to_string(), r.thrust_scale)])
                    .collect()
            })
            .unwrap_or_default();
        Saved {
            snapshot: self.system.snapshot(),
            parameters,
            use_input: self.use_input,
            thrust_input: self.thrust_input,
        }
    }

    fn load(&mut self, saved: &Saved) -> Result<(), String> {
        let mut case = self.case.clone();
        for (key, value) in &saved.parameters {
            case = case.with(key, *value).map_err(|e| e.to_string())?;
        }
        self.case = case;
        self.use_input = saved.use_input;
        self.thrust_input = saved.thrust_input;
        self.rebuild()?;
        self.system
            .restore(&saved.snapshot)
            .map_err(|e| e.to_string())
    }
}

/// The values one `fmi3GetFloat64` call reads, each computed at most once in the call: an
/// importer asks for many outputs at a time, and every output comes from one evaluation.
struct Reading<'a> {
    inst: &'a Instance,
    snapshot: OnceCell<Snapshot>,
    derivatives: OnceCell<Vec<f64>>,
    outputs: OnceCell<Vec<f64>>,
    indicators: OnceCell<Vec<f64>>,
    resolved: OnceCell<Result<Resolved, String>>,
}

impl<'a> Reading<'a> {
    fn new(inst: &'a Instance) -> Self {
        Reading {
            inst,
            snapshot: OnceCell::new(),
            derivatives: OnceCell::new(),
            outputs: OnceCell::new(),
            indicators: OnceCell::new(),
            resolved: OnceCell::new(),
        }
    }

    fn float(&self, vr: u32) -> Result<f64, String> {
        let inst = self.inst;
        let v = inst
            .variables
            .get(vr as usize)
            .ok_or_else(|| format!("no variable has value reference {vr}"))?;
        let snapshot = || self.snapshot.get_or_init(|| inst.system.snapshot());
        let resolved = || {
            self.resolved
                .get_or_init(|| {
                    inst.case
                        .for_model(inst.info)
                        .map(|c| c.resolved)
                        .map_err(|e| e.to_string())
                })
                .as_ref()
                .map_err(|e| e.clone())
        };
        Ok(match v.role {
            Role::Time => snapshot().t,
            Role::State(i) => snapshot().x[i],
            Role::Derivative(i) => self.derivatives.get_or_init(|| inst.system.derivatives())[i],
            Role::Parameter(k) => resolved()?.parameters[k],
            Role::ThrustScale => resolved()?.thrust_scale,
            Role::ThrustInput => inst.thrust_input,
            Role::Thrust => inst.system.thrust(),
            Role::Output(k) => self.outputs.get_or_init(|| inst.system.outputs())[k],
            Role::Indicator(i) => self.indicators.get_or_init(|| inst.system.indicators())[i],
            Role::Event(i) => (EVENT_OUTPUTS[i].read)(&snapshot().events).unwrap_or(-1.0),
            Role::UseThrustInput => return Err(format!("{} is a Boolean", v.name)),
        })
    }
}

/// The variables of a model's FMU for a case.
pub fn table(
    info: &'static ModelInfo,
    case: &Case,
    system: &dyn System,
) -> Result<Vec<Variable>, String> {
    let model_case = case.for_model(info).map_err(|e| e.to_string())?;
    Ok(variables(
        info,
        &model_case,
        &system.snapshot().x,
        &system.indicator_names(),
    ))
}

unsafe fn instance<'a>(p: *mut c_void) -> Option<&'a mut Instance> {
    (p as *mut Instance).as_mut()
}

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

/// The resource folder from the resource path the importer gives (a path, or a file URI).
unsafe fn resources(p: *const c_char) -> Option<PathBuf> {
    let t = text(p);
    if t.is_empty() {
        return None;
    }
    Some(PathBuf::from(t.strip_prefix("file://").unwrap_or(&t)))
}

/// Run `f` on an instance, turning a panic or a missing instance into an error status.
unsafe fn with(p: *mut c_void, f: impl FnOnce(&mut Instance) -> Status) -> Status {
    let Some(inst) = instance(p) else {
        return ERROR;
    };
    let inst_ptr = inst as *mut Instance;
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(&mut *inst_ptr))) {
        Ok(status) => status,
        Err(_) => {
            (*inst_ptr).say(ERROR, "internal error (a panic in the FMU)");
            ERROR
        }
    }
}

unsafe fn slice<'a, T>(p: *const T, n: usize) -> &'a [T] {
    if n == 0 || p.is_null() {
        &[]
    } else {
        std::slice::from_raw_parts(p, n)
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> &'a mut [T] {
    if n == 0 || p.is_null() {
        &mut []
    } else {
        std::slice::from_raw_parts_mut(p, n)
    }
}

// ---- Common functions ----

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    _: *mut c_void,
    _: bool,
    _: usize,
    _: *const *const c_char,
) -> Status {
    OK
}

unsafe fn instantiate(
    token: *const c_char,
    resource_path: *const c_char,
    environment: *mut c_void,
    log: Log,
) -> *mut c_void {
    let token = text(token);
    match std::panic::catch_unwind(|| Instance::new(&token, resources(resource_path))) {
        Ok(Ok(mut inst)) => {
            inst.environment = environment;
            inst.log = log;
            Box::into_raw(Box::new(inst)) as *mut c_void
        }
        Ok(Err(message)) => {
            if let Some(log) = log {
                let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
                log(
                    environment,
                    ERROR,
                    c"logStatusError".as_ptr(),
                    text.as_ptr(),
                );
            }
            std::ptr::null_mut()
        }
        Err(_) => std::ptr::null_mut(),
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    environment: *mut c_void,
    log: Log,
) -> *mut c_void {
    instantiate(token, resource_path, environment, log)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    _name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    _event_mode_used: bool,
    _early_return_allowed: bool,
    _required: *const u32,
    _n_required: usize,
    environment: *mut c_void,
    log: Log,
    _intermediate_update: *const c_void,
) -> *mut c_void {
    instantiate(token, resource_path, environment, log)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _: *const c_char,
    _: *const c_char,
    _: *const c_char,
    _: bool,
    _: bool,
    _: *mut c_void,
    _: Log,
    _: *const c_void,
    _: *const c_void,
    _: *const c_void,
) -> *mut c_void {
    std::ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(p: *mut c_void) {
    if !p.is_null() {
        drop(Box::from_raw(p as *mut Instance));
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    p: *mut c_void,
    tolerance_defined: bool,
    tolerance: f64,
    start_time: f64,
    _stop_time_defined: bool,
    _stop_time: f64,
) -> Status {
    with(p, |inst| {
        if tolerance_defined && tolerance > 0.0 {
            inst.rtol = tolerance.min(1e-6);
        }
        if start_time != 0.0 {
            return inst.fail("the launch starts at ignition: startTime must be 0");
        }
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(p: *mut c_void) -> Status {
    with(p, |_| OK)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(p: *mut c_void) -> Status {
    with(p, |_| OK)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(p: *mut c_void) -> Status {
    with(p, |_| OK)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(p: *mut c_void) -> Status {
    with(p, |inst| match inst.rebuild() {
        Ok(()) => OK,
        Err(e) => inst.fail(&e),
    })
}

// ---- Getting and setting values ----

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    p: *mut c_void,
    vrs: *const u32,
    n_vrs: usize,
    values: *mut f64,
    n_values: usize,
) -> Status {
    with(p, |inst| {
        let (vrs, values) = (slice(vrs, n_vrs), slice_mut(values, n_values));
        if vrs.len() != values.len() {
            return inst.fail("fmi3GetFloat64: as many values as value references, please");
        }
        let reading = Reading::new(inst);
        for (vr, out) in vrs.iter().zip(values) {
            match reading.float(*vr) {
                Ok(v) => *out = v,
                Err(e) => return inst.fail(&e),
            }
        }
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    p: *mut c_void,
    vrs: *const u32,
    n_vrs: usize,
    values: *const f64,
    n_values: usize,
) -> Status {
    with(p, |inst| {
        let (vrs, values) = (slice(vrs, n_vrs), slice(values, n_values));
        if vrs.len() != values.len() {
            return inst.fail("fmi3SetFloat64: as many values as value references, please");
        }
        for (vr, v) in vrs.iter().zip(values) {
            if let Err(e) = inst.set_float(*vr, *v) {
                return inst.fail(&e);
            }
        }
        OK
    })
}

fn is_switch(inst: &Instance, vr: u32) -> bool {
    inst.variables
        .get(vr as usize)
        .is_some_and(|v| v.role == Role::UseThrustInput)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    p: *mut c_void,
    vrs: *const u32,
    n_vrs: usize,
    values: *mut bool,
    n_values: usize,
) -> Status {
    with(p, |inst| {
        let (vrs, values) = (slice(vrs, n_vrs), slice_mut(values, n_values));
        for (vr, out) in vrs.iter().zip(values) {
            if !is_switch(inst, *vr) {
                return inst.fail(&format!("value reference {vr} is not a Boolean"));
            }
            *out = inst.use_input;
        }
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    p: *mut c_void,
    vrs: *const u32,
    n_vrs: usize,
    values: *const bool,
    n_values: usize,
) -> Status {
    with(p, |inst| {
        let (vrs, values) = (slice(vrs, n_vrs), slice(values, n_values));
        for (vr, v) in vrs.iter().zip(values) {
            if !is_switch(inst, *vr) {
                return inst.fail(&format!("value reference {vr} is not a Boolean"));
            }
            inst.use_input = *v;
            inst.apply_input();
        }
        OK
    })
}

/// The value types the FMU has none of: asking for one is an error.
macro_rules! no_such_type {
    ($($get:ident $set:ident),*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(p: *mut c_void, _: *const u32, n: usize, _: *mut c_void, _: usize) -> Status {
            if n == 0 { return OK; }
            with(p, |inst| inst.fail(concat!(stringify!($get), ": the FMU has no variable of this type")))
        }
        #[no_mangle]
        pub unsafe extern "C" fn $set(p: *mut c_void, _: *const u32, n: usize, _: *const c_void, _: usize) -> Status {
            if n == 0 { return OK; }
            with(p, |inst| inst.fail(concat!(stringify!($set), ": the FMU has no variable of this type")))
        }
    )*};
}

no_such_type!(
    fmi3GetFloat32 fmi3SetFloat32, fmi3GetInt8 fmi3SetInt8, fmi3GetUInt8 fmi3SetUInt8,
    fmi3GetInt16 fmi3SetInt16, fmi3GetUInt16 fmi3SetUInt16, fmi3GetInt32 fmi3SetInt32,
    fmi3GetUInt32 fmi3SetUInt32, fmi3GetInt64 fmi3SetInt64, fmi3GetUInt64 fmi3SetUInt64,
    fmi3GetString fmi3SetString, fmi3GetClock fmi3SetClock
);

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    p: *mut c_void,
    _: *const u32,
    n: usize,
    _: *mut usize,
    _: *mut *const u8,
    _: usize,
) -> Status {
    if n == 0 {
        return OK;
    }
    with(p, |inst| {
        inst.fail("fmi3GetBinary: the FMU has no Binary variable")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    p: *mut c_void,
    _: *const u32,
    n: usize,
    _: *const usize,
    _: *const *const u8,
    _: usize,
) -> Status {
    if n == 0 {
        return OK;
    }
    with(p, |inst| {
        inst.fail("fmi3SetBinary: the FMU has no Binary variable")
    })
}

// ---- Dependencies, FMU state, derivatives ----

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    p: *mut c_void,
    _: u32,
    _: *mut usize,
) -> Status {
    with(p, |inst| {
        inst.fail("the FMU gives no variable dependencies (its model structure lists none)")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    p: *mut c_void,
    _: u32,
    _: *mut usize,
    _: *mut u32,
    _: *mut usize,
    _: *mut i32,
    _: usize,
) -> Status {
    with(p, |inst| {
        inst.fail("the FMU gives no variable dependencies (its model structure lists none)")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(p: *mut c_void, state: *mut *mut c_void) -> Status {
    with(p, |inst| {
        if state.is_null() {
            return inst.fail("fmi3GetFMUState: no place for the state");
        }
        let saved = Box::new(inst.save());
        if !(*state).is_null() {
            drop(Box::from_raw(*state as *mut Saved));
        }
        *state = Box::into_raw(saved) as *mut c_void;
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(p: *mut c_void, state: *mut c_void) -> Status {
    with(p, |inst| match (state as *const Saved).as_ref() {
        Some(saved) => match inst.load(saved) {
            Ok(()) => OK,
            Err(e) => inst.fail(&e),
        },
        None => inst.fail("fmi3SetFMUState: no state"),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(_: *mut c_void, state: *mut *mut c_void) -> Status {
    if !state.is_null() && !(*state).is_null() {
        drop(Box::from_raw(*state as *mut Saved));
        *state = std::ptr::null_mut();
    }
    OK
}

fn serialized(saved: &Saved) -> Vec<u8> {
    serde_json::to_vec(saved).unwrap_or_default()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    p: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    with(p, |inst| match (state as *const Saved).as_ref() {
        Some(saved) if !size.is_null() => {
            *size = serialized(saved).len();
            OK
        }
        _ => inst.fail("fmi3SerializedFMUStateSize: no state"),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    p: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    with(p, |inst| match (state as *const Saved).as_ref() {
        Some(saved) => {
            let data = serialized(saved);
            if data.len() > size {
                return inst.fail("fmi3SerializeFMUState: the buffer is smaller than fmi3SerializedFMUStateSize said");
            }
            slice_mut(bytes, data.len()).copy_from_slice(&data);
            OK
        }
        None => inst.fail("fmi3SerializeFMUState: no state"),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    p: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    with(p, |inst| {
        match serde_json::from_slice::<Saved>(slice(bytes, size)) {
            Ok(saved) if !state.is_null() => {
                *state = Box::into_raw(Box::new(saved)) as *mut c_void;
                OK
            }
            Ok(_) => inst.fail("fmi3DeserializeFMUState: no place for the state"),
            Err(e) => inst.fail(&format!(
                "fmi3DeserializeFMUState: not a saved state of this FMU ({e})"
            )),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    p: *mut c_void,
    unknowns: *const u32,
    n_unknowns: usize,
    knowns: *const u32,
    n_knowns: usize,
    seed: *const f64,
    n_seed: usize,
    sensitivity: *mut f64,
    n_sensitivity: usize,
) -> Status {
    with(p, |inst| {
        let (unknowns, knowns) = (slice(unknowns, n_unknowns), slice(knowns, n_knowns));
        let (seed, out) = (slice(seed, n_seed), slice_mut(sensitivity, n_sensitivity));
        if knowns.len() != seed.len() || unknowns.len() != out.len() {
            return inst.fail("fmi3GetDirectionalDerivative: one seed per known and one sensitivity per unknown, please");
        }
        let n = 2 * inst.info.coordinates.len();
        let (mut dx, mut dthrust) = (vec![0.0; n], 0.0);
        for (vr, s) in knowns.iter().zip(seed) {
            match inst.variables.get(*vr as usize).map(|v| v.role) {
                Some(Role::State(i)) => dx[i] += s,
                Some(Role::ThrustInput) => dthrust += if inst.use_input { *s } else { 0.0 },
                _ => return inst.fail(&format!("fmi3GetDirectionalDerivative: value reference {vr} is not a state or the thrust input")),
            }
        }
        let (derivatives, outputs) = inst.system.directional(&dx, dthrust);
        for (vr, o) in unknowns.iter().zip(out) {
            *o = match inst.variables.get(*vr as usize).map(|v| v.role) {
                Some(Role::Derivative(i)) => derivatives[i],
                Some(Role::Output(k)) => outputs[k],
                Some(Role::State(i)) => dx[i],
                Some(Role::Thrust) => dthrust,
                _ => return inst.fail(&format!("fmi3GetDirectionalDerivative: value reference {vr} is not a derivative or an output")),
            };
        }
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    p: *mut c_void,
    _: *const u32,
    _: usize,
    _: *const u32,
    _: usize,
    _: *const f64,
    _: usize,
    _: *mut f64,
    _: usize,
) -> Status {
    with(p, |inst| {
        inst.fail("the FMU provides directional derivatives, not adjoint ones")
    })
}

// ---- Configuration and clocks: none ----

macro_rules! not_provided {
    ($($name:ident),*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(p: *mut c_void) -> Status {
            with(p, |inst| inst.fail(concat!(stringify!($name), ": the FMU has no structural parameters or clocks")))
        }
    )*};
}

not_provided!(fmi3EnterConfigurationMode, fmi3ExitConfigurationMode);

macro_rules! no_clocks {
    ($($name:ident),*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(p: *mut c_void, _: *const u32, _: usize, _: *mut c_void, _: *mut c_void) -> Status {
            with(p, |inst| inst.fail(concat!(stringify!($name), ": the FMU has no clocks")))
        }
    )*};
}

no_clocks!(
    fmi3GetIntervalDecimal,
    fmi3GetIntervalFraction,
    fmi3GetShiftDecimal,
    fmi3GetShiftFraction,
    fmi3SetIntervalDecimal,
    fmi3SetIntervalFraction,
    fmi3SetShiftDecimal,
    fmi3SetShiftFraction
);

#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(p: *mut c_void) -> Status {
    with(p, |_| OK)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    p: *mut c_void,
    discrete_states_need_update: *mut bool,
    terminate: *mut bool,
    nominals_changed: *mut bool,
    values_changed: *mut bool,
    next_event_time_defined: *mut bool,
    _next_event_time: *mut f64,
) -> Status {
    with(p, |inst| {
        let ends = inst.system.handle_events();
        let put = |p: *mut bool, v: bool| {
            if !p.is_null() {
                *p = v;
            }
        };
        put(discrete_states_need_update, false);
        put(terminate, ends);
        put(nominals_changed, false);
        put(values_changed, true);
        put(next_event_time_defined, false);
        OK
    })
}

// ---- Model Exchange ----

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(p: *mut c_void) -> Status {
    with(p, |_| OK)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    p: *mut c_void,
    _: bool,
    enter_event_mode: *mut bool,
    terminate: *mut bool,
) -> Status {
    with(p, |_| {
        for f in [enter_event_mode, terminate] {
            if !f.is_null() {
                *f = false;
            }
        }
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(p: *mut c_void, t: f64) -> Status {
    with(p, |inst| {
        let x = inst.system.snapshot().x;
        inst.system.set(t, &x);
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    p: *mut c_void,
    x: *const f64,
    n: usize,
) -> Status {
    with(p, |inst| {
        let x = slice(x, n);
        if x.len() != 2 * inst.info.coordinates.len() {
            return inst.fail("fmi3SetContinuousStates: wrong number of states");
        }
        let t = inst.system.snapshot().t;
        inst.system.set(t, x);
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(p: *mut c_void, x: *mut f64, n: usize) -> Status {
    with(p, |inst| {
        let s = inst.system.snapshot();
        let out = slice_mut(x, n);
        if out.len() != s.x.len() {
            return inst.fail("fmi3GetContinuousStates: wrong number of states");
        }
        out.copy_from_slice(&s.x);
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    p: *mut c_void,
    dx: *mut f64,
    n: usize,
) -> Status {
    with(p, |inst| {
        let d = inst.system.derivatives();
        let out = slice_mut(dx, n);
        if out.len() != d.len() {
            return inst.fail("fmi3GetContinuousStateDerivatives: wrong number of states");
        }
        out.copy_from_slice(&d);
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(p: *mut c_void, z: *mut f64, n: usize) -> Status {
    with(p, |inst| {
        let values = inst.system.indicators();
        let out = slice_mut(z, n);
        if out.len() != values.len() {
            return inst.fail("fmi3GetEventIndicators: wrong number of event indicators");
        }
        out.copy_from_slice(&values);
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    p: *mut c_void,
    nominals: *mut f64,
    n: usize,
) -> Status {
    with(p, |_| {
        slice_mut(nominals, n).fill(1.0);
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(p: *mut c_void, n: *mut usize) -> Status {
    with(p, |inst| {
        if !n.is_null() {
            *n = inst.system.indicator_count();
        }
        OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(p: *mut c_void, n: *mut usize) -> Status {
    with(p, |inst| {
        if !n.is_null() {
            *n = 2 * inst.info.coordinates.len();
        }
        OK
    })
}

// ---- Co-Simulation ----

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(p: *mut c_void) -> Status {
    with(p, |_| OK)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    p: *mut c_void,
    _: *const u32,
    _: usize,
    _: *const i32,
    _: *mut f64,
    _: usize,
) -> Status {
    with(p, |inst| inst.fail("the FMU gives no output derivatives"))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    p: *mut c_void,
    current: f64,
    step: f64,
    _no_set_prior: bool,
    event_handling_needed: *mut bool,
    terminate: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Status {
    with(p, |inst| {
        let put = |p: *mut bool, v: bool| {
            if !p.is_null() {
                *p = v;
            }
        };
        put(event_handling_needed, false);
        put(early_return, false);
        let now = inst.system.snapshot().t;
        if (now - current).abs() > 1e-12 * current.abs().max(1.0) {
            inst.say(
                WARNING,
                &format!("fmi3DoStep from {current} s, but the FMU is at {now} s"),
            );
        }
        if inst.system.snapshot().terminated {
            put(terminate, true);
            if !last_successful_time.is_null() {
                *last_successful_time = now;
            }
            return OK;
        }
        match inst.system.step_to(current + step, inst.rtol) {
            Ok(reached) => {
                let ended = inst.system.snapshot().terminated;
                put(terminate, ended);
                if !last_successful_time.is_null() {
                    *last_successful_time = reached;
                }
                OK
            }
            Err(e) => inst.fail(&e.to_string()),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(p: *mut c_void, _: u32, _: f64) -> Status {
    with(p, |inst| inst.fail("the FMU has no model partitions"))
}
