//! Dormand–Prince 8(5,3): an eighth-order explicit Runge–Kutta pair with a fifth-order error
//! estimate corrected by a third-order one, and a seventh-order continuous extension from
//! three more stages. For smooth problems at tight tolerances it takes far fewer steps than
//! DOPRI5.
//!
//! The coefficients are Hairer's published ones (Hairer, Nørsett & Wanner, *Solving ODEs I*,
//! and their DOP853 code), to 30 digits; the tests check them against the order conditions.
//! Mind c_12 = c_13 = 1: a right-hand side that depends on x needs them.

use super::integrator::{
    after_non_finite, first_derivative, initial_step, trial_step, Counters, Dense, Options, Step,
    StepError,
};
use super::vector::Vector;

/// The nodes c_1 … c_16 (c_12 = c_13 = 1: stage 12 and the new state's derivative sit at the step's end).
#[rustfmt::skip]
#[allow(clippy::excessive_precision)]
pub const NODES: [f64; 16] = [
    0.0, 0.526001519587677318785587544488e-01, 0.789002279381515978178381316732e-01, 0.118350341907227396726757197510e+00,
    0.281649658092772603273242802490e+00, 0.333333333333333333333333333333e+00, 0.25e+00, 0.307692307692307692307692307692e+00,
    0.651282051282051282051282051282e+00, 0.6e+00, 0.857142857142857142857142857142e+00, 1.0,
    1.0, 0.1e+00, 0.2e+00, 0.777777777777777777777777777778e+00,
];
/// a_ij by row (stage i = 1 … 16); row 13 holds the weights b_j of the eighth-order solution,
/// rows 14–16 the three stages of the dense output.
#[rustfmt::skip]
#[allow(clippy::excessive_precision)]
pub const COEFFICIENTS: [[f64; 16]; 16] = [
    [
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        5.26001519587677318785587544488e-2, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        2.95875854768068491816892993775e-2, 0.0, 8.87627564304205475450678981324e-2, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        2.41365134159266685502369798665e-1, 0.0, -8.84549479328286085344864962717e-1, 9.24834003261792003115737966543e-1,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        3.7037037037037037037037037037e-2, 0.0, 0.0, 1.70828608729473871279604482173e-1,
        1.25467687566822425016691814123e-1, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        3.7109375e-2, 0.0, 0.0, 1.70252211019544039314978060272e-1,
        6.02165389804559606850219397283e-2, -1.7578125e-2, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        3.70920001185047927108779319836e-2, 0.0, 0.0, 1.70383925712239993810214054705e-1,
        1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2, 8.27378916381402288758473766002e-3, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        6.24110958716075717114429577812e-1, 0.0, 0.0, -3.36089262944694129406857109825e0,
        -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1, 2.01540675504778934086186788979e1, -4.34898841810699588477366255144e1,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        4.77662536438264365890433908527e-1, 0.0, 0.0, -2.48811461997166764192642586468e0,
        -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1, 1.52792336328824235832596922938e1, -3.32882109689848629194453265587e1,
        -2.03312017085086261358222928593e-2, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        -9.3714243008598732571704021658e-1, 0.0, 0.0, 5.18637242884406370830023853209e0,
        1.09143734899672957818500254654e0, -8.14978701074692612513997267357e0, -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
        2.49360555267965238987089396762e0, -3.0467644718982195003823669022e0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        2.27331014751653820792359768449e0, 0.0, 0.0, -1.05344954667372501984066689879e1,
        -2.00087205822486249909675718444e0, -1.79589318631187989172765950534e1, 2.79488845294199600508499808837e1, -2.85899827713502369474065508674e0,
        -8.87285693353062954433549289258e0, 1.23605671757943030647266201528e1, 6.43392746015763530355970484046e-1, 0.0,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        5.42937341165687622380535766363e-2, 0.0, 0.0, 0.0,
        0.0, 4.45031289275240888144113950566e0, 1.89151789931450038304281599044e0, -5.8012039600105847814672114227e0,
        3.1116436695781989440891606237e-1, -1.52160949662516078556178806805e-1, 2.01365400804030348374776537501e-1, 4.47106157277725905176885569043e-2,
        0.0, 0.0, 0.0, 0.0,
    ],
    [
        5.61675022830479523392909219681e-2, 0.0, 0.0, 0.0,
        0.0, 0.0, 2.53500210216624811088794765333e-1, -2.46239037470802489917441475441e-1,
        -1.24191423263816360469010140626e-1, 1.5329179827876569731206322685e-1, 8.20105229563468988491666602057e-3, 7.56789766054569976138603589584e-3,
        -8.298e-3, 0.0, 0.0, 0.0,
    ],
    [
        3.18346481635021405060768473261e-2, 0.0, 0.0, 0.0,
        0.0, 2.83009096723667755288322961402e-2, 5.35419883074385676223797384372e-2, -5.49237485713909884646569340306e-2,
        0.0, 0.0, -1.08347328697249322858509316994e-4, 3.82571090835658412954920192323e-4,
        -3.40465008687404560802977114492e-4, 1.41312443674632500278074618366e-1, 0.0, 0.0,
    ],
    [
        -4.28896301583791923408573538692e-1, 0.0, 0.0, 0.0,
        0.0, -4.69762141536116384314449447206e0, 7.68342119606259904184240953878e0, 4.06898981839711007970213554331e0,
        3.56727187455281109270669543021e-1, 0.0, 0.0, 0.0,
        -1.39902416515901462129418009734e-3, 2.9475147891527723389556272149e0, -9.15095847217987001081870187138e0, 0.0,
    ],
];
/// The weights of the third-order estimate (with b, Hairer's bhh).
#[rustfmt::skip]
#[allow(clippy::excessive_precision)]
pub const THIRD_ORDER: [f64; 16] = [
    0.244094488188976377952755905512e+00, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0,
    0.733846688281611857341361741547e+00, 0.0, 0.0, 0.220588235294117647058823529412e-01,
    0.0, 0.0, 0.0, 0.0,
];
/// The weights of the fifth-order error estimate (Hairer's er).
#[rustfmt::skip]
#[allow(clippy::excessive_precision)]
pub const FIFTH_ORDER_ERROR: [f64; 16] = [
    0.1312004499419488073250102996e-01, 0.0, 0.0, 0.0,
    0.0, -0.1225156446376204440720569753e+01, -0.4957589496572501915214079952e+00, 0.1664377182454986536961530415e+01,
    -0.3503288487499736816886487290e+00, 0.3341791187130174790297318841e+00, 0.8192320648511571246570742613e-01, -0.2235530786388629525884427845e-01,
    0.0, 0.0, 0.0, 0.0,
];
/// The dense output's rows d_4 … d_7 (Hairer's d4j … d7j).
#[rustfmt::skip]
#[allow(clippy::excessive_precision)]
pub const DENSE: [[f64; 16]; 4] = [
    [
        -0.84289382761090128651353491142e+01, 0.0, 0.0, 0.0,
        0.0, 0.56671495351937776962531783590e+00, -0.30689499459498916912797304727e+01, 0.23846676565120698287728149680e+01,
        0.21170345824450282767155149946e+01, -0.87139158377797299206789907490e+00, 0.22404374302607882758541771650e+01, 0.63157877876946881815570249290e+00,
        -0.88990336451333310820698117400e-01, 0.18148505520854727256656404962e+02, -0.91946323924783554000451984436e+01, -0.44360363875948939664310572000e+01,
    ],
    [
        0.10427508642579134603413151009e+02, 0.0, 0.0, 0.0,
        0.0, 0.24228349177525818288430175319e+03, 0.16520045171727028198505394887e+03, -0.37454675472269020279518312152e+03,
        -0.22113666853125306036270938578e+02, 0.77334326684722638389603898808e+01, -0.30674084731089398182061213626e+02, -0.93321305264302278729567221706e+01,
        0.15697238121770843886131091075e+02, -0.31139403219565177677282850411e+02, -0.93529243588444783865713862664e+01, 0.35816841486394083752465898540e+02,
    ],
    [
        0.19985053242002433820987653617e+02, 0.0, 0.0, 0.0,
        0.0, -0.38703730874935176555105901742e+03, -0.18917813819516756882830838328e+03, 0.52780815920542364900561016686e+03,
        -0.11573902539959630126141871134e+02, 0.68812326946963000169666922661e+01, -0.10006050966910838403183860980e+01, 0.77771377980534432092869265740e+00,
        -0.27782057523535084065932004339e+01, -0.60196695231264120758267380846e+02, 0.84320405506677161018159903784e+02, 0.11992291136182789328035130030e+02,
    ],
    [
        -0.25693933462703749003312586129e+02, 0.0, 0.0, 0.0,
        0.0, -0.15418974869023643374053993627e+03, -0.23152937917604549567536039109e+03, 0.35763911791061412378285349910e+03,
        0.93405324183624310003907691704e+02, -0.37458323136451633156875139351e+02, 0.10409964950896230045147246184e+03, 0.29840293426660503123344363579e+02,
        -0.43533456590011143754432175058e+02, 0.96324553959188282948394950600e+02, -0.39177261675615439165231486172e+02, -0.14972683625798562581422125276e+03,
    ],
];

/// Σ_j row_j k_j over the first `n` stages (the zero coefficients skipped at compile time once
/// inlined with a constant row).
#[inline(always)]
fn combination<Y: Vector>(k: &[Y; 16], row: &[f64; 16], n: usize) -> Y {
    let mut acc = Y::zero();
    for j in 0..n {
        if row[j] != 0.0 {
            acc = acc + k[j] * row[j];
        }
    }
    acc
}

/// The twelve stages of a step of size h from (x, y) with k_1 = f(x, y) in `k[0]`, and the
/// eighth-order state at x + h.
#[inline(always)]
fn stages<Y: Vector>(
    f: &mut impl FnMut(f64, &Y) -> Y,
    x: f64,
    y: &Y,
    h: f64,
    k: &mut [Y; 16],
    x_end: f64,
) -> Y {
    for i in 1..12 {
        let xi = if i == 11 { x_end } else { x + NODES[i] * h };
        k[i] = f(xi, &(*y + combination(k, &COEFFICIENTS[i], i) * h));
    }
    *y + combination(k, &COEFFICIENTS[12], 12) * h
}

/// Hairer's step control, from a trial's error `err` (≤ 1 accepts) with size h: whether it
/// is accepted and the next size; `fac_old` and `rejected_last` carry from step to step.
/// Steps shrink at most to 1/3 and grow at most sixfold; a PI term (Hairer's beta = 0.04)
/// steadies them: on the reference launch at rtol 1e-9, 5 rejected steps instead of 13.
pub fn control(err: f64, h: f64, fac_old: &mut f64, rejected_last: &mut bool) -> (bool, f64) {
    const SAFE: f64 = 0.9;
    const BETA: f64 = 0.04;
    const EXPO: f64 = 1.0 / 8.0 - BETA * 0.2;
    const SHRINK: f64 = 1.0 / 0.333;
    const GROW: f64 = 1.0 / 6.0;
    let fac11 = err.powf(EXPO);
    if err > 1.0 {
        *rejected_last = true;
        return (false, h / (fac11 / SAFE).min(SHRINK));
    }
    let mut h_new = h / (fac11 / fac_old.powf(BETA) / SAFE).clamp(GROW, SHRINK);
    *fac_old = err.max(1e-4);
    if *rejected_last {
        h_new = h_new.min(h);
    }
    *rejected_last = false;
    (true, h_new)
}

/// The eighth-order state at x0 + h from (x0, y0) with f0 = f(x0, y0): one step without
/// error control.
pub fn exact_step<Y: Vector>(
    f: &mut impl FnMut(f64, &Y) -> Y,
    x0: f64,
    y0: &Y,
    f0: &Y,
    h: f64,
) -> Y {
    let mut k = [Y::zero(); 16];
    k[0] = *f0;
    stages(f, x0, y0, h, &mut k, x0 + h)
}

/// The continuous extension of `step` from its stages k_1 … k_13 (k_13 = f at the step's
/// end): the three more stages, written into k_14 … k_16.
pub fn densify<Y: Vector>(f: &mut impl FnMut(f64, &Y) -> Y, step: &mut Step<Y>, k: &mut [Y; 16]) {
    let (x, y, h) = (step.x0, step.y0, step.x1 - step.x0);
    for i in 13..16 {
        k[i] = f(
            x + NODES[i] * h,
            &(y + combination(k, &COEFFICIENTS[i], i) * h),
        );
    }
    let ydiff = step.y1 - y;
    let bspl = k[0] * h - ydiff;
    step.dense = Dense::Dop853 {
        r: [
            ydiff,
            bspl,
            ydiff - k[12] * h - bspl,
            combination(k, &DENSE[0], 16) * h,
            combination(k, &DENSE[1], 16) * h,
            combination(k, &DENSE[2], 16) * h,
            combination(k, &DENSE[3], 16) * h,
        ],
    };
}

/// Hairer's DOP853 error: the fifth-order estimate, scaled down where the third-order one
/// shows the fifth is pessimistic, err = |h| E5² / √(n (E5² + 0.01 E3²)).
fn error<Y: Vector>(opts: &Options, k: &[Y; 16], y: &Y, y_new: &Y, h: f64) -> f64 {
    let e5 = combination(k, &FIFTH_ORDER_ERROR, 12);
    let e3 = combination(k, &COEFFICIENTS[12], 12) - combination(k, &THIRD_ORDER, 12);
    let (mut s5, mut s3) = (0.0, 0.0);
    for i in 0..Y::DIM {
        let scale = opts.atol + opts.rtol * y.get(i).abs().max(y_new.get(i).abs());
        s5 += (e5.get(i) / scale).powi(2);
        s3 += (e3.get(i) / scale).powi(2);
    }
    let deno = if s5 + 0.01 * s3 > 0.0 {
        s5 + 0.01 * s3
    } else {
        1.0
    };
    h.abs() * s5 * (1.0 / (Y::DIM as f64 * deno)).sqrt()
}

/// A DOP853 integrator of y' = f(x, y).
pub struct Dop853<Y: Vector, F: FnMut(f64, &Y) -> Y> {
    f: F,
    x: f64,
    y: Y,
    k1: Y,
    h: f64,
    rejected_last: bool,
    fac_old: f64,
    /// The stages of the current trial, then of the last accepted step (whose continuous
    /// extension [`Dop853::densify`] completes on demand).
    k: [Y; 16],
    /// Where the last accepted step began.
    last_x0: f64,
    opts: Options,
    /// Work done so far.
    pub counters: Counters,
}

impl<Y: Vector, F: FnMut(f64, &Y) -> Y> Dop853<Y, F> {
    /// Start at (x0, y0); `x_end` only sets the direction and scale of the first step.
    pub fn new(mut f: F, x0: f64, y0: Y, x_end: f64, opts: Options) -> Result<Self, StepError> {
        let k1 = first_derivative(&mut f, x0, &y0)?;
        let mut counters = Counters {
            evaluations: 1,
            ..Counters::default()
        };
        let h = initial_step(&mut f, (x0, &y0, &k1), x_end, &opts, 8, &mut counters);
        Ok(Dop853 {
            f,
            x: x0,
            y: y0,
            k1,
            h,
            rejected_last: false,
            fac_old: 1e-4,
            k: [Y::zero(); 16],
            last_x0: f64::NAN,
            opts,
            counters,
        })
    }

    /// The current position.
    pub fn x(&self) -> f64 {
        self.x
    }

    /// The step size it will try next.
    pub fn h(&self) -> f64 {
        self.h
    }

    /// The right-hand side.
    pub fn rhs(&mut self) -> &mut F {
        &mut self.f
    }

    /// The eighth-order state at x0 + h from (x0, y0) with f0 = f(x0, y0), without error
    /// control (to land exactly on an event).
    pub fn exact_step(&mut self, x0: f64, y0: &Y, f0: &Y, h: f64) -> Y {
        self.counters.evaluations += 11;
        exact_step(&mut self.f, x0, y0, f0, h)
    }

    /// Complete the continuous extension of the step just taken (three more stages): only
    /// the steps in which something is located or sampled need it.
    ///
    /// # Panics
    /// If `step` is not the last one taken.
    pub fn densify(&mut self, step: &mut Step<Y>) {
        if !matches!(step.dense, Dense::Pending) {
            return;
        }
        assert!(
            step.x1 == self.x && step.x0 == self.last_x0,
            "densify: not the last step taken"
        );
        self.counters.evaluations += 3;
        densify(&mut self.f, step, &mut self.k);
    }

    /// Take one accepted step, not beyond `x_end`; its continuous extension is left to
    /// [`Dop853::densify`].
    pub fn step(&mut self, x_end: f64) -> Result<Step<Y>, StepError> {
        loop {
            let (h, last) = trial_step(self.x, self.h, x_end, &self.opts, &self.counters)?;
            let (x, y) = (self.x, self.y);
            let x_new = if last { x_end } else { x + h };
            let k = &mut self.k;
            k[0] = self.k1;
            let y_new = stages(&mut self.f, x, &y, h, k, x_new);
            self.counters.evaluations += 11;
            let err = error(&self.opts, &self.k, &y, &y_new, h);
            if !err.is_finite() || !y_new.is_finite() {
                // Non-finite trial: retry smaller; give up only when the step cannot shrink.
                self.counters.rejected += 1;
                self.rejected_last = true;
                self.h = h * 0.1;
                after_non_finite(x, h, self.h)?;
                continue;
            }
            let (accepted, h_new) = control(err, h, &mut self.fac_old, &mut self.rejected_last);
            if !accepted {
                self.counters.rejected += 1;
                self.h = h_new;
                continue;
            }
            self.counters.accepted += 1;
            // The new state's derivative: the next step's first stage.
            self.k[12] = (self.f)(x_new, &y_new);
            self.counters.evaluations += 1;
            let step = Step {
                x0: x,
                x1: x_new,
                y0: y,
                y1: y_new,
                f0: self.k[0],
                f1: self.k[12],
                dense: Dense::Pending,
            };
            self.last_x0 = x;
            self.x = x_new;
            self.y = y_new;
            self.k1 = self.k[12];
            self.h = h_new;
            return Ok(step);
        }
    }
}
