//! The line-tracing robot of the paper (Okano et al., *Verification of Safety
//! Properties of a Program for Line Tracing Robot using a Timed Automaton
//! Model*), as reconstructed in `docs/line-tracer-model.md`: a
//! controller `C` running the LeJOS loop *sample → (ds) decide → (da)
//! motors react → sleep dt*, and an update automaton `U` that moves the
//! robot once per time unit by equations (5)–(8) of the paper, with the
//! pseudo-sine table [`SIN`].
//!
//! [`line_tracer`] builds the network for a [`Params`] (whose default is the
//! paper's Table 5); [`line_tracer_parametric`] the same network with the sensor
//! delay, the actuator delay and the sensor distance as network parameters
//! over a [`ParameterGrid`], for parameter synthesis; [`queries`] lists the paper's ten queries and this
//! crate's extras, each with the paper's verdict and the verdict `docs/line-tracer-model.md` §3
//! gives for the three parameter sets of [`ParamSet`]; [`VALUE_QUERIES`]
//! the value queries that give what queries 7 and 8 only bound.
//!
//! ```
//! use clocksmith::models::line_tracer::{line_tracer, Params};
//! let net = line_tracer(&Params::default()).unwrap();
//! let names: Vec<&str> = net.processes().iter().map(|p| p.name.as_str()).collect();
//! assert_eq!(names, ["C", "U"]);
//! ```

use crate::model::{ModelError, Network};
use std::fmt;

/// Table 3 of the paper, completed (`docs/line-tracer-model.md` §2.4): `SIN[k]`
/// is the pseudo `100·sin` of every angle in `[10k, 10k+10)` degrees. The
/// printed rows (k = 0..=7 and 35) are kept verbatim; the others are
/// `round(100·sin(10k+5°))`, the value at the middle of the bin.
pub const SIN: [i64; 36] = [
    8, 26, 42, 57, 71, 82, 91, 96, 100, // 0..=8
    100, 97, 91, 82, 71, 57, 42, 26, 9, // 9..=17
    -9, -26, -42, -57, -71, -82, -91, -97, -100, // 18..=26
    -100, -97, -91, -82, -71, -57, -42, -26, -9, // 27..=35
];

/// A sensor's position relative to the robot's centre, in polar form.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sensor {
    /// Distance from the centre (the paper's `l`).
    pub distance: i64,
    /// Angle from the heading, in degrees, counter-clockwise (the paper's `a`).
    pub angle: i64,
}

/// The parameters of the model. [`Params::default`] is the paper's Table 5.
///
/// Distances are in the paper's length unit, angles in degrees, delays in
/// update periods (one time unit).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Params {
    /// Width of the black track line `wc` (black iff `|y| <= wc/2`).
    pub track_width: i64,
    /// Distance between the wheels `w`.
    pub wheel_base: i64,
    /// Offset of the left sensor `los`.
    pub left_sensor: Sensor,
    /// Offset of the right sensor `ros`.
    pub right_sensor: Sensor,
    /// High wheel speed `hs`.
    pub high_speed: i64,
    /// Low wheel speed `ls`.
    pub low_speed: i64,
    /// Initial x, along the line.
    pub x0: i64,
    /// Initial y, across the line (positive: left of it).
    pub y0: i64,
    /// Initial heading θ in degrees, `0..=359`.
    pub theta0: i64,
    /// Sensor delay `ds`: the controller decides `ds` after sampling.
    pub ds: i64,
    /// Actuator delay `da`: the motors react `da` after the decision.
    pub da: i64,
    /// Sleep time `dt` of the control loop.
    pub dt: i64,
    /// The plain-interleaving variant: drop the tie-break `u == 0` from the
    /// controller's guards (`docs/line-tracer-model.md` §5, K11), so that at an
    /// instant where both automata can move, either may go first.
    pub interleave: bool,
}

impl Default for Params {
    /// Table 5 of the paper, with the tie-break.
    fn default() -> Self {
        Params {
            track_width: 100,
            wheel_base: 120,
            left_sensor: Sensor {
                distance: 180,
                angle: 30,
            },
            right_sensor: Sensor {
                distance: 180,
                angle: -30,
            },
            high_speed: 12,
            low_speed: 6,
            x0: -200,
            y0: 200,
            theta0: 340,
            ds: 1,
            da: 1,
            dt: 2,
            interleave: false,
        }
    }
}

impl Params {
    /// The parameters of a named set.
    pub fn of(set: ParamSet) -> Params {
        let base = Params::default();
        match set {
            ParamSet::Base => base,
            ParamSet::L170 => Params {
                left_sensor: Sensor {
                    distance: 170,
                    ..base.left_sensor
                },
                right_sensor: Sensor {
                    distance: 170,
                    ..base.right_sensor
                },
                ..base
            },
            ParamSet::Ds4 => Params { ds: 4, ..base },
        }
    }

    /// The named set these parameters are, if any (the interleaving
    /// variant is none of them).
    pub fn set(&self) -> Option<ParamSet> {
        ParamSet::ALL.into_iter().find(|&s| Params::of(s) == *self)
    }
}

/// The parameter sets of `docs/line-tracer-model.md` §3.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ParamSet {
    /// Table 5 of the paper.
    Base,
    /// Both sensor distances 170 instead of 180.
    L170,
    /// Sensor delay 4 instead of 1.
    Ds4,
}

impl ParamSet {
    /// The three sets, in the order of `docs/line-tracer-model.md`.
    pub const ALL: [ParamSet; 3] = [ParamSet::Base, ParamSet::L170, ParamSet::Ds4];

    /// The set's name in `docs/line-tracer-model.md`: `base`, `l170`, `ds4`.
    pub fn name(self) -> &'static str {
        match self {
            ParamSet::Base => "base",
            ParamSet::L170 => "l170",
            ParamSet::Ds4 => "ds4",
        }
    }
}

impl fmt::Display for ParamSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The parameter ranges of [`line_tracer_parametric`]: the sensor delay `DS`,
/// the actuator delay `DA` and `K`, with both sensors at distance
/// `step * K` (so that a step of 10 is expressible).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ParameterGrid {
    /// Range of `DS`, inclusive.
    pub ds: (i64, i64),
    /// Range of `DA`, inclusive.
    pub da: (i64, i64),
    /// Range of `K`, inclusive.
    pub k: (i64, i64),
    /// The sensor distance per unit of `K`.
    pub step: i64,
}

impl ParameterGrid {
    /// The grid of the synthesis experiment: ds ∈ 1..=6, da ∈ 1..=4 and
    /// the sensor distance ∈ 100..=200 in steps of 10 (K ∈ 10..=20).
    pub const PAPER: ParameterGrid = ParameterGrid {
        ds: (1, 6),
        da: (1, 4),
        k: (10, 20),
        step: 10,
    };

    /// The sensor distance of `k`.
    pub fn distance(&self, k: i64) -> i64 {
        self.step * k
    }
}

/// How the sensor distances enter the model: `step * K + offset` for each
/// sensor, with `K` in `k`. A single valuation (`k` one value) is a constant.
#[derive(Clone, Copy, Debug)]
struct Distances {
    k: (i64, i64),
    left: (i64, i64),
    right: (i64, i64),
}

/// The colour (`BLACK` = 1, `WHITE` = 0) under a sensor at `s` from the
/// pose `(y, theta)`, as the model's `updateL`/`updateR` compute it.
fn colour(p: &Params, y: i64, theta: i64, s: Sensor) -> i64 {
    let d = (theta + s.angle).rem_euclid(360);
    let sy = y + s.distance * SIN[(d / 10) as usize] / 100;
    i64::from(-(p.track_width / 2) <= sy && sy <= p.track_width / 2)
}

/// The line tracer of `docs/line-tracer-model.md` §2 for `p`: processes `C`
/// (the controller) and `U` (the update automaton), variables `x`, `y`,
/// `theta`, `wl`, `wr`, `sl`, `sr`, `lid`, `rid` and clocks `c`, `u`.
///
/// The initial colours `sl`, `sr` (and the sampled `lid`, `rid`) are those
/// under the sensors at the initial pose; for Table 5 both are white, as
/// `docs/line-tracer-model.md` states.
///
/// # Errors
/// A [`ModelError`] when the parameters do not make a model: an initial
/// pose outside the variables' ranges, a negative delay, a zero wheel base.
pub fn line_tracer(p: &Params) -> Result<Network, ModelError> {
    let d = Distances {
        k: (0, 0),
        left: (0, p.left_sensor.distance),
        right: (0, p.right_sensor.distance),
    };
    build(p, (p.ds, p.ds), (p.da, p.da), d)
}

/// The line tracer of [`line_tracer`] with network parameters `DS` (the
/// sensor delay), `DA` (the actuator delay) and `K` (both sensors at
/// distance `grid.step * K`) over `grid`; every other value from `p`
/// (whose `ds`, `da` and sensor distances are ignored). A parameter whose
/// range has one value is a constant, so `DS = p.ds`, `DA = p.da` and
/// `step * K` equal to `p`'s distances give exactly [`line_tracer`]'s runs.
///
/// ```
/// use clocksmith::models::line_tracer::{line_tracer_parametric, Params, ParameterGrid};
/// let grid = ParameterGrid { ds: (1, 6), da: (1, 1), k: (18, 18), step: 10 };
/// let net = line_tracer_parametric(&Params::default(), &grid).unwrap();
/// assert_eq!(net.parameters().len(), 1); // DS; DA and K are constants
/// ```
///
/// # Errors
/// As [`line_tracer`]; and a [`ModelError::ConstantEvaluation`] if the
/// colour under a sensor at the initial pose is not the same for every
/// distance of the range (the initial colours are constants of the model).
pub fn line_tracer_parametric(p: &Params, grid: &ParameterGrid) -> Result<Network, ModelError> {
    let d = Distances {
        k: grid.k,
        left: (grid.step, 0),
        right: (grid.step, 0),
    };
    build(p, grid.ds, grid.da, d)
}

/// The colour under `sensor` (at `distance(k)`) at the initial pose, the
/// same for every `k` of the range.
fn initial_colour(
    p: &Params,
    name: &str,
    sensor: Sensor,
    (step, offset): (i64, i64),
    (lo, hi): (i64, i64),
) -> Result<i64, ModelError> {
    let at = |k: i64| {
        let s = Sensor {
            distance: step * k + offset,
            ..sensor
        };
        colour(p, p.y0, p.theta0, s)
    };
    let first = at(lo);
    match (lo..=hi).find(|&k| at(k) != first) {
        None => Ok(first),
        Some(k) => Err(ModelError::ConstantEvaluation {
            at: format!("line tracer, initial colour under the {name} sensor"),
            expr: format!("distance {} * K + {}", step, offset),
            reason: format!(
                "the colour at the initial pose differs between K = {lo} and K = {k}; \
                 the initial colours must not depend on the parameters"
            ),
        }),
    }
}

fn build(p: &Params, ds: (i64, i64), da: (i64, i64), d: Distances) -> Result<Network, ModelError> {
    let sl0 = initial_colour(p, "left", p.left_sensor, d.left, d.k)?;
    let sr0 = initial_colour(p, "right", p.right_sensor, d.right, d.k)?;
    let sin: &[i64] = &SIN;
    // `({ p.interleave } || u == 0)` is the controller's tie-break `u == 0`
    // (K11), or `true` in the plain-interleaving variant. It comes first in
    // each guard so that the builder folds `true && g` to `g`: the variant then
    // has exactly the guards of `docs/line-tracer-model.md` without the
    // conjunct.
    crate::network! {
        // ---- constants (Table 5; LL/LA = los, RL/RA = ros) ----
        const WC: i32 = { p.track_width };      // black iff |y| <= WC/2
        const W: i32 = { p.wheel_base };        // distance between the wheels
        // Sensor distances `LSTEP * K + LOFF` and `RSTEP * K + ROFF`.
        const LSTEP: i32 = { d.left.0 };
        const LOFF: i32 = { d.left.1 };
        const RSTEP: i32 = { d.right.0 };
        const ROFF: i32 = { d.right.1 };
        const LA: i32 = { p.left_sensor.angle };
        const RA: i32 = { p.right_sensor.angle };
        const HS: i32 = { p.high_speed };
        const LS: i32 = { p.low_speed };
        param DS: { ds.0 }..={ ds.1 };          // sensor delay
        param DA: { da.0 }..={ da.1 };          // actuator delay
        param K: { d.k.0 }..={ d.k.1 };         // sensor distance, see LSTEP
        const DT: i32 = { p.dt };               // sleep time of the control loop
        const P: i32 = 1;                       // period of the update automaton
        const PI100: i32 = 314;                 // 100 * pi
        const KDEG: i32 = 180;                  // degrees per pi in equation (8)
        const XMAX: i32 = 1000;
        const XRESET: i32 = 50;                 // x > XMAX  =>  x := XRESET
        const WHITE: i32 = 0;
        const BLACK: i32 = 1;
        const SIN: [i32; 36] = { sin };         // Table 3 completed, see `SIN`

        // ---- state variables (Table 1) ----
        var x: -1000..=1100 = { p.x0 };
        var y: -1000..=1000 = { p.y0 };
        var theta: 0..=359 = { p.theta0 };
        var wl: 0..=HS = HS;                    // wheel speeds: the motors already run
        var wr: 0..=HS = HS;
        var sl: 0..=1 = { sl0 };                // colour under the left / right sensor
        var sr: 0..=1 = { sr0 };
        var lid: 0..=1 = { sl0 };               // colours sampled by the program
        var rid: 0..=1 = { sr0 };
        clock c;                                // controller clock
        clock u;                                // update-automaton clock

        // ---- pseudo trigonometry on integer degrees in [0,359] ----
        fn norm(p: i32) -> i32 { (p + 360) % 360 }
        fn sin_t(d: i32) -> i32 { SIN[d / 10] }
        fn cos_t(d: i32) -> i32 { SIN[((d + 90) % 360) / 10] }

        // ---- the update automaton's functions (equations (5)-(8)) ----
        fn alpha() -> i32 { KDEG * 100 * (wr - wl) / (PI100 * W) }
        fn update_t() { theta = norm(theta + alpha()); }
        fn update_x() {
            x = x + ((wl + wr) / 2) * cos_t(theta) / 100;
            if x > XMAX { x = XRESET; }
        }
        fn update_y() { y = y + ((wl + wr) / 2) * sin_t(theta) / 100; }
        fn on_line(py: i32) -> i32 {
            if py >= -(WC / 2) && py <= WC / 2 { BLACK } else { WHITE }
        }
        // The sensors' x coordinates (slx, srx) do not matter on a straight
        // course: only their y coordinates decide the colours.
        fn update_l() { sl = on_line(y + (LSTEP * K + LOFF) * sin_t(norm(theta + LA)) / 100); }
        fn update_r() { sr = on_line(y + (RSTEP * K + ROFF) * sin_t(norm(theta + RA)) / 100); }

        // The controller: sample, (ds) decide, (da) motors react, sleep dt.
        automaton C {
            init location Init { invariant: c <= DS }
            location goStraight { invariant: c <= DA }
            location turnLeft { invariant: c <= DA }
            location turnRight { invariant: c <= DA }
            location unwanted { invariant: c <= DA }
            location Sleep { invariant: c <= DT }

            // C1-C4: decide on the colours sampled ds ago (Table 4).
            edge Init -> goStraight {
                guard: ({ p.interleave } || u == 0) && c >= DS && lid == WHITE && rid == WHITE,
                update: { c = 0; },
            }
            edge Init -> turnLeft {
                guard: ({ p.interleave } || u == 0) && c >= DS && lid == BLACK && rid == WHITE,
                update: { c = 0; },
            }
            edge Init -> turnRight {
                guard: ({ p.interleave } || u == 0) && c >= DS && lid == WHITE && rid == BLACK,
                update: { c = 0; },
            }
            edge Init -> unwanted {
                guard: ({ p.interleave } || u == 0) && c >= DS && lid == BLACK && rid == BLACK,
                update: { c = 0; },
            }
            // C5-C8: the motors react da later; a sensor on black slows the
            // wheel on its own side, which steers towards the line (K2).
            edge goStraight -> Sleep {
                guard: ({ p.interleave } || u == 0) && c >= DA,
                update: { wl = HS; wr = HS; c = 0; },
            }
            edge turnLeft -> Sleep {
                guard: ({ p.interleave } || u == 0) && c >= DA,
                update: { wl = LS; wr = HS; c = 0; },
            }
            edge turnRight -> Sleep {
                guard: ({ p.interleave } || u == 0) && c >= DA,
                update: { wl = HS; wr = LS; c = 0; },
            }
            edge unwanted -> Sleep {
                guard: ({ p.interleave } || u == 0) && c >= DA,
                update: { wl = LS; wr = LS; c = 0; },
            }
            // C9: after the sleep, sample the colours for the next round.
            edge Sleep -> Init {
                guard: ({ p.interleave } || u == 0) && c >= DT,
                update: { lid = sl; rid = sr; c = 0; },
            }
        }

        // The update automaton: one atomic step per period (K5, K9).
        automaton U {
            init location Wait { invariant: u <= P }
            committed location PosUpd;
            committed location SenseUpd;

            edge Wait -> PosUpd { guard: u >= P, update: { u = 0; update_t(); } }
            edge PosUpd -> SenseUpd { update: { update_x(); update_y(); } }
            edge SenseUpd -> Wait { update: { update_l(); update_r(); } }
        }

        system C, U;
    }
}

/// A verdict per parameter set of [`ParamSet`]: `None` where there is
/// nothing to compare with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VerdictsBySet {
    /// For [`ParamSet::Base`].
    pub base: Option<bool>,
    /// For [`ParamSet::L170`].
    pub l170: Option<bool>,
    /// For [`ParamSet::Ds4`].
    pub ds4: Option<bool>,
}

impl VerdictsBySet {
    /// The verdict for `set`.
    pub fn get(&self, set: ParamSet) -> Option<bool> {
        match set {
            ParamSet::Base => self.base,
            ParamSet::L170 => self.l170,
            ParamSet::Ds4 => self.ds4,
        }
    }
}

const fn v(base: Option<bool>, l170: Option<bool>, ds4: Option<bool>) -> VerdictsBySet {
    VerdictsBySet { base, l170, ds4 }
}

const T: Option<bool> = Some(true);
const F: Option<bool> = Some(false);
const NONE: Option<bool> = None;

/// One query of the line tracer's table.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PaperQuery {
    /// `"1"`–`"10"` for the paper's queries, in its numbering; other ids
    /// for the extras.
    pub id: &'static str,
    /// The query in clocksmith's syntax.
    pub text: String,
    /// What it means, in a few words.
    pub meaning: &'static str,
    /// What the paper reports.
    pub paper: VerdictsBySet,
    /// What this model gives (`docs/line-tracer-model.md` §3 for the paper's queries; for the
    /// extras, what both of clocksmith's engines compute).
    pub model: VerdictsBySet,
}

impl PaperQuery {
    /// Whether this is one of the paper's ten queries.
    pub fn is_paper(&self) -> bool {
        self.id.parse::<u32>().is_ok_and(|n| (1..=10).contains(&n))
    }
}

/// The paper's queries as printed: id, text, meaning, paper, `docs/line-tracer-model.md` §3.
const PAPER: [(&str, &str, &str, VerdictsBySet, VerdictsBySet); 10] = [
    (
        "1",
        "E<> (900 < x)",
        "the robot gets beyond x = 900",
        v(T, NONE, NONE),
        v(T, T, T),
    ),
    (
        "2",
        "E<> C.turnRight",
        "the controller turns right",
        v(T, NONE, NONE),
        v(T, T, T),
    ),
    (
        "3",
        "E<> C.turnLeft",
        "the controller turns left",
        v(T, NONE, NONE),
        v(T, T, T),
    ),
    (
        "4",
        "E<> C.unwanted",
        "both sensors see black (not a requirement)",
        v(F, T, NONE),
        v(F, F, F),
    ),
    (
        "5",
        "A[] not C.unwanted",
        "both sensors never see black",
        v(T, F, NONE),
        v(T, T, T),
    ),
    (
        "6",
        "E<> C.goStraight",
        "the controller goes straight",
        v(T, NONE, NONE),
        v(T, T, T),
    ),
    (
        "7",
        "A[] ((x > 280) imply (-100 < y && y < 100))",
        "once stable, the robot stays near the line",
        v(T, NONE, NONE),
        v(T, T, T),
    ),
    (
        "8",
        "A[] ((x > 280) imply (theta < 10 || 350 < theta))",
        "once stable, the robot heads along the line",
        v(T, NONE, NONE),
        v(T, T, F),
    ),
    (
        "9",
        "E<> ((x > 280) imply C.turnRight)",
        "meant: once stable, it still turns right (vacuous as printed)",
        v(T, NONE, NONE),
        v(T, T, T),
    ),
    (
        "10",
        "E<> ((x > 280) imply C.turnLeft)",
        "meant: once stable, it still turns left (vacuous as printed)",
        v(T, NONE, NONE),
        v(T, T, T),
    ),
];

/// The paper's requirements: every query but 4 ("Every query, except for
/// query (4), represents a specification that the line tracer has to
/// satisfy").
pub const REQUIRED: [&str; 9] = ["1", "2", "3", "5", "6", "7", "8", "9", "10"];

/// The table: the paper's ten queries as printed, then the extras —
/// `9'` and `10'`, the nested properties queries 9 and 10 were meant to be;
/// `all`, the conjunction of the paper's requirements in one formula (which
/// UPPAAL could not check); and `deadlock`, `A[] not deadlock`.
///
/// `9'` and `10'` fail for every set: once settled, the robot heads at a θ
/// in `[0, 9]`, where one step moves it by `dy = 12 * 8 / 100 = 0`, so it
/// drives straight along the line forever and never turns again.
pub fn queries() -> Vec<PaperQuery> {
    let mut out: Vec<PaperQuery> = PAPER
        .iter()
        .map(|&(id, text, meaning, paper, model)| PaperQuery {
            id,
            text: text.to_string(),
            meaning,
            paper,
            model,
        })
        .collect();
    let conjunction = REQUIRED
        .iter()
        .filter_map(|id| PAPER.iter().find(|q| q.0 == *id))
        .map(|q| format!("({})", q.1))
        .collect::<Vec<_>>()
        .join(" and ");
    out.extend([
        PaperQuery {
            id: "9'",
            text: "A[] (x > 280 imply E<> C.turnRight)".into(),
            meaning: "once stable, it can always still turn right",
            paper: v(NONE, NONE, NONE),
            model: v(F, F, F),
        },
        PaperQuery {
            id: "10'",
            text: "x > 280 --> C.turnLeft".into(),
            meaning: "once stable, it always turns left again",
            paper: v(NONE, NONE, NONE),
            model: v(F, F, F),
        },
        PaperQuery {
            id: "all",
            text: conjunction,
            meaning: "all the paper's requirements at once",
            // "Each of these queries (except for query (4)) was verified",
            // "query (5) is no longer verified" (l170), "the verification
            // fails" (ds4).
            paper: v(T, F, F),
            model: v(T, T, F),
        },
        PaperQuery {
            id: "deadlock",
            text: "A[] not deadlock".into(),
            meaning: "the robot never stops",
            paper: v(NONE, NONE, NONE),
            model: v(T, T, T),
        },
    ]);
    out
}

/// The table's value queries (UPPAAL's `sup` and `inf`), by id: the
/// extremes of `y` and `θ` once the robot is stable (`x > 280`), the values
/// that queries 7 (`-100 < y < 100`) and 8 (`θ < 10 || 350 < θ`) only
/// bound.
pub const VALUE_QUERIES: [(&str, &str); 2] = [
    ("sup", "sup{x > 280}: y, theta"),
    ("inf", "inf{x > 280}: y, theta"),
];
