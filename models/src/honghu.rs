//! Vehicle data of the quadrotor tail-sitter "Hong Hu" (Lu et al. 2023, §8.1).
//!
//! Every number is either quoted from a source named in its doc comment or derived here from
//! quoted numbers by the arithmetic shown. The paper gives mass, span, cruise speed, hover
//! throttle and the 13° level-flight pitch at 18 m/s (Fig. 15); wing chord, aerodynamic model
//! constants and inertia are estimates sized to reproduce those figures.
//!
//! Body frame (ARCHITECTURE.md §3.1): FRD, `x_b` the nose and thrust axis, `y_b` along the right
//! wing, `z_b` completing the frame. The wing is a plate in the `x_b`–`y_b` plane (chord along
//! `x_b`).

use nalgebra::Matrix3;

const DEG: f64 = std::f64::consts::PI / 180.0;

// ---------------------------------------------------------------------------------------------
// Quoted data
// ---------------------------------------------------------------------------------------------

/// Take-off mass, kg (Lu et al. §8.1: "weighs 2.4 kg").
pub const MASS: f64 = 2.4;
/// Wing span b, m (Lu et al. §8.1: "wingspan of 90 cm").
pub const SPAN: f64 = 0.9;
/// Cruise airspeed, m/s (Lu et al. §8.1).
pub const CRUISE_AIRSPEED: f64 = 18.0;
/// Throttle at hover, fraction of full throttle (Lu et al. §8.1: 43 %); `k_T = thr_h / 9.81`.
pub const HOVER_THROTTLE: f64 = 0.43;
/// Pitch angle in level flight at 18 m/s, rad (Lu et al. Fig. 15 and §8.3.1: 13°).
pub const LEVEL_FLIGHT_PITCH: f64 = 13.0 * DEG;
/// Gravity magnitude, m/s² (ARCHITECTURE.md §3.1; the paper prints 9.8 in eq. (1), §8.1 uses 9.81).
pub const GRAVITY: f64 = 9.81;
/// Air density, kg/m³ (ISA sea level).
pub const AIR_DENSITY: f64 = 1.225;

// ---------------------------------------------------------------------------------------------
// Wing sizing
// ---------------------------------------------------------------------------------------------

/// Mean aerodynamic chord c̄, m: sized so that level flight at 18 m/s trims at α ≈ 13°.
///
/// Rectangular planform, S = b·c̄. Level flight (eq. (22) with γ = 90°) needs
/// `G(α) := C_L + C_D tan α = h = W / (q S)` (eq. (23) with |v̇ − g| = g), with
/// W = 2.4·9.81 = 23.544 N and q = ½·1.225·18² = 198.45 Pa. With the lift curve of this file
/// (Helmbold slope for A = b/c̄, gentle sigmoid stall centred at 16°, sharpness 8/rad) at
/// α = 13°: C_L = 0.815, C_D = 0.187, so `G = 0.815 + 0.187·tan 13° = 0.858` and
/// `S = 23.544 / (198.45·0.858) = 0.1383 m²`, i.e. c̄ = 0.1537 m, rounded to c̄ = 0.154 m
/// (S = 0.1386 m²; the tabulated model then trims at α = 12.96°, see the trim test). The
/// chord is larger than a sharp-stall sizing would need (0.126 m) because the gentle stall
/// rounds the lift curve: C_L(13°) is 0.815 instead of the linear 0.96.
pub const MEAN_CHORD: f64 = 0.154;
/// Wing (reference) area S = b·c̄ = 0.9·0.154 = 0.1386 m².
pub const WING_AREA: f64 = SPAN * MEAN_CHORD;
/// Aspect ratio A = b²/S = b/c̄ = 5.84.
pub const ASPECT_RATIO: f64 = SPAN / MEAN_CHORD;

// ---------------------------------------------------------------------------------------------
// Longitudinal aerodynamic model (table generator, `tailsitter_aero::EnvelopeModel`)
// ---------------------------------------------------------------------------------------------
//
// Design requirement beyond the 13° cruise trim: the level-flight function
// `G(α) = C_L(α) + C_D(α) tan α` must be strictly increasing on (0°, 90°) (and, the model
// being odd in α, on (−90°, 0°)), so that eq. (22) with γ = 90° has exactly one root for every
// airspeed and the trim α(V) falls continuously from 90° in hover to 13° at 18 m/s, as Lu et
// al. Fig. 15 shows for the hover→cruise transition; with a sharp stall G has a fold and the
// trim must jump across stall. The stall constants below are chosen for that: G′ ≥ 1.1/rad
// over (0°, 90°) (minimum near α = 26°, see the aero tests), which also keeps the level trim
// changing by less than 1° per 0.1 m/s of airspeed. For climb, descent and acceleration
// (γ ≠ 90° in eq. (22)) the root on the lift side, α ∈ (γ − 180°, γ), stays unique for every
// h ∈ (0, 50] up to |γ| ≈ 142° (the trim tests check |γ| ≤ 140°).

/// Section lift slope a₀ of a symmetric airfoil, 1/rad (0.1 per degree, the textbook measured
/// value for thin symmetric sections, Anderson "Fundamentals of Aerodynamics" §4.9).
pub const AIRFOIL_LIFT_SLOPE: f64 = 5.73;
/// Wing lift slope C_Lα, 1/rad: Helmbold's low-aspect-ratio formula
/// `C_Lα = a₀ / (√(1 + (a₀/(πA))²) + a₀/(πA))` with a₀ = 5.73, A = 5.844 → 4.2143
/// (a unit test re-evaluates the formula).
pub const LIFT_SLOPE: f64 = 4.214_283_931_637_849;
/// Oswald efficiency e for the pre-stall induced drag `C_L²/(π e A)` (typical straight wing,
/// Raymer "Aircraft Design" §12.6: 0.7–0.85).
pub const OSWALD_EFFICIENCY: f64 = 0.8;
/// Stall location α₀ of the sigmoid blend, rad (Gill & D'Andrea eq. (A7)): σ(α₀) = 0.51 for
/// eq. (A7) itself, 0.39 after the renormalization described under the sharpness.
///
/// A gentle, early-starting stall: quadrotor tail-sitters have low-aspect-ratio wings largely
/// immersed in the four propellers' slipstream, and their wind-tunnel lift curves (Lyu et al.
/// 2018a, reproduced as Lu et al. Fig. 2) show no sharp break: C_L rounds off and then keeps
/// high values post-stall instead of dropping to the flat-plate curve. With the sharpness below
/// the lift rises to C_L = 1.01 at 20° and stays on a plateau of 1.05–1.07 from 25° to 45°
/// (C_L,max = 1.07 at α ≈ 34°) before following the flat plate `2 sin α cos α` to zero at 90°.
/// A later centre (20°–24°) with the same sharpness gives a higher lift peak that then drops
/// faster than `C_D tan α` rises: G′ falls below 1/rad and the trim α moves by more than 1° per
/// 0.1 m/s around 15 m/s (checked when tuning).
pub const STALL_ANGLE: f64 = 16.0 * DEG;
/// Sharpness M of the sigmoid blend, 1/rad (eq. (A7)): each logistic goes 10 %–90 % within
/// ±ln 9 / M = ±15.7°, so the flow separates progressively: σ = 0.17 at 10°, 0.56 at 20°,
/// 0.85 at 30°, 0.96 at 40° (versus ±4.2° for the M = 30 of a sharp stall). The blend is
/// renormalized to σ(0) = 0 (see `EnvelopeModel::blend`), so the slope at α = 0 stays
/// exactly Helmbold's despite the gentle sigmoid (σ(0) of eq. (A7) itself would be 0.18 here).
pub const STALL_SHARPNESS: f64 = 8.0;
/// Zero-lift drag coefficient C_D0 (referenced to S), from an equivalent flat-plate-area
/// build-up f = C_D0·S of the draggy quad tail-sitter at 18 m/s:
/// wing profile 0.012·0.1386 = 0.0017 m², fuselage/battery box 0.08 m × 0.08 m × C_D 0.6 =
/// 0.0038 m², four MN5006 motors Ø56 mm × C_D 0.8 = 0.0079 m², four 13×10 propellers
/// (windmilling/lightly loaded hubs and blades) ≈ 0.0030 m², motor-mount fins, landing legs,
/// camera rod ≈ 0.0009 m²: f ≈ 0.0173 m² → C_D0 = 0.0173/0.1386 = 0.125. This puts the
/// 18 m/s trim thrust at ≈ 5.3 N, 22 % of the weight.
pub const ZERO_LIFT_DRAG: f64 = 0.125;
/// Normal-flow drag C_D90 of the post-stall flat plate `C_D90 sin²α` (Hoerner "Fluid-Dynamic
/// Drag" ch. 3: rectangular plates of aspect ratio 5–10 normal to the flow, 1.2–1.25); with
/// C_D0 the drag at α = 90° is 1.325.
pub const NORMAL_DRAG: f64 = 1.2;
/// Centre of gravity behind the leading edge, in chords. The centre of pressure of the model
/// moves as `x_cp/c̄ = 0.5 − 0.25 cos α` (quarter chord attached, mid chord at 90°, three
/// quarters in reversed flow), so the static margin at small α is 0.25 − 0.20 = 5 % c̄:
/// statically stable, as a tail-less tail-sitter needs to be, and small.
pub const CG_CHORD_FRACTION: f64 = 0.20;

// ---------------------------------------------------------------------------------------------
// Lateral aerodynamic model (assumed geometry of the vertical surfaces)
// ---------------------------------------------------------------------------------------------

/// Total area of the vertical motor-mount/landing-gear fins, m² (assumed: two plates
/// 0.15 m × 0.10 m; Hong Hu has no other vertical tail).
pub const FIN_AREA: f64 = 0.03;
/// Fin centroid behind the centre of gravity, m (assumed: the fins reach aft of the trailing
/// edge as landing legs).
pub const FIN_ARM: f64 = 0.10;
/// Fin lift slope, 1/rad: Helmbold with a₀ = 5.73 and an effective aspect ratio 2 (plates of
/// aspect ratio ≈ 1 end-plated by the wing) → 2.53, rounded to 2.5.
pub const FIN_LIFT_SLOPE: f64 = 2.5;
/// Lateral projected area for cross-flow drag, m²: fins 0.030 + fuselage side
/// 0.25 m × 0.08 m = 0.020 + four motor nacelles 0.06 m × 0.05 m = 0.012 → 0.062 m².
pub const SIDE_AREA: f64 = 0.062;
/// Cross-flow drag coefficient of plates and boxes broadside to the flow (Hoerner ch. 3).
pub const CROSS_FLOW_DRAG: f64 = 1.2;
/// Fuselage/battery box volume, m³ (0.25 m × 0.08 m × 0.08 m), for its destabilizing Munk
/// yawing moment `ΔC_nβ = −2 Vol/(S b)` (Munk's slender-body theory).
pub const FUSELAGE_VOLUME: f64 = 0.25 * 0.08 * 0.08;
/// Effective dihedral of the straight wing–nacelle combination, rad (assumed 2°; the wing has
/// no geometric dihedral, tip and nacelle effects give a small stable roll-due-to-sideslip).
pub const EFFECTIVE_DIHEDRAL: f64 = 2.0 * DEG;

/// Side-force slope C_Yβ, 1/rad: the fins, `−a_v S_v / S` = −2.5·0.03/0.1386 = −0.541.
pub const SIDE_FORCE_SLOPE: f64 = -FIN_LIFT_SLOPE * FIN_AREA / WING_AREA;
/// Cross-flow side-force coefficient at β = ±90° (referenced to S): `C_D,x S_y / S`
/// = 1.2·0.062/0.1386 = 0.537, applied as `−C_Y,x sin β |sin β|`.
pub const SIDE_CROSS_FLOW: f64 = CROSS_FLOW_DRAG * SIDE_AREA / WING_AREA;
/// Dihedral effect C_lβ, 1/rad: strip theory for a rectangular wing, `−C_Lα Γ / 4`
/// = −4.214·0.0349/4 = −0.037 (Etkin & Reid, dihedral contribution).
pub const ROLL_STIFFNESS: f64 = -LIFT_SLOPE * EFFECTIVE_DIHEDRAL / 4.0;
/// Weathercock stability C_nβ, 1/rad: fins `(l_v/b)·a_v S_v/S` = 0.111·0.541 = 0.0601 minus
/// the fuselage Munk moment `2 Vol/(S b)` = 0.0257 → 0.034.
pub const YAW_STIFFNESS: f64 = FIN_ARM / SPAN * FIN_LIFT_SLOPE * FIN_AREA / WING_AREA
    - 2.0 * FUSELAGE_VOLUME / (WING_AREA * SPAN);
/// Yawing moment of the fins' cross-flow drag at large β (per `sin β |sin β|`):
/// `(l_v/b)·C_D,x S_v/S` = 0.111·1.2·0.03/0.1386 = 0.029.
pub const YAW_CROSS_FLOW: f64 = FIN_ARM / SPAN * CROSS_FLOW_DRAG * FIN_AREA / WING_AREA;

// ---------------------------------------------------------------------------------------------
// Rate damping (nondimensional rates p b/2V, q c̄/2V, r b/2V)
// ---------------------------------------------------------------------------------------------

/// Roll damping C_lp: strip theory for an untapered wing, `−C_Lα/6` = −0.702
/// (Etkin & Reid; each strip sees Δα = p y / V).
pub const ROLL_DAMPING: f64 = -LIFT_SLOPE / 6.0;
/// Pitch damping C_mq: quasi-steady thin-airfoil theory for pitching about the quarter chord,
/// 2-D value −π/4, scaled to the finite wing by C_Lα/2π → `−C_Lα/8` = −0.527 (tail-less:
/// there is no tail term).
pub const PITCH_DAMPING: f64 = -LIFT_SLOPE / 8.0;
/// Yaw damping C_nr: strip theory of the profile drag `−C_D0/3` = −0.042 plus the fins
/// `−2 a_v S_v l_v² / (S b²)` = −2·2.5·0.03·0.01/(0.1386·0.81) = −0.013 → −0.055.
pub const YAW_DAMPING: f64 = -ZERO_LIFT_DRAG / 3.0
    - 2.0 * FIN_LIFT_SLOPE * FIN_AREA * FIN_ARM * FIN_ARM / (WING_AREA * SPAN * SPAN);

// ---------------------------------------------------------------------------------------------
// Mass distribution and inertia (estimated from the geometry)
// ---------------------------------------------------------------------------------------------

/// Mass of one motor plus propeller, kg (T-MOTOR MN5006: 0.143 kg, APC 13×10: ≈ 0.027 kg).
pub const ROTOR_MASS: f64 = 0.17;
/// Mass of the wing with spars and the fins, kg (assumed carbon-fibre structure).
pub const WING_MASS: f64 = 0.52;
/// Mass of the fuselage box: battery, onboard computer, autopilot, camera, kg
/// (the remainder: 2.4 − 0.52 − 4·0.17 = 1.20).
pub const BODY_MASS: f64 = MASS - WING_MASS - 4.0 * ROTOR_MASS;
/// Rotor hubs ahead of the centre of gravity along `x_b`, m (assumed).
pub const ROTOR_X: f64 = 0.10;
/// Rotor offsets along `±y_b`, m (assumed X layout clearing Ø0.33 m props: 0.44 m apart).
pub const ROTOR_Y: f64 = 0.22;
/// Rotor offsets along `±z_b`, m (assumed: on the fins, 0.34 m apart).
pub const ROTOR_Z: f64 = 0.17;
/// Fuselage box length along `x_b`, m.
pub const BODY_LENGTH: f64 = 0.25;
/// Fuselage box width along `y_b` and height along `z_b`, m.
pub const BODY_WIDTH: f64 = 0.08;

/// Roll inertia J_xx, kg·m²: wing as a thin plate `m b²/12` = 0.0351, four rotors as point
/// masses `4 m_r (y² + z²)` = 0.0526, box `m (w² + w²)/12` = 0.0013 → 0.089.
pub const INERTIA_XX: f64 = WING_MASS * SPAN * SPAN / 12.0
    + 4.0 * ROTOR_MASS * (ROTOR_Y * ROTOR_Y + ROTOR_Z * ROTOR_Z)
    + BODY_MASS * (2.0 * BODY_WIDTH * BODY_WIDTH) / 12.0;
/// Pitch inertia J_yy, kg·m²: wing `m c̄²/12` = 0.0010, rotors `4 m_r (x² + z²)` = 0.0265,
/// box `m (l² + w²)/12` = 0.0069 → 0.034.
pub const INERTIA_YY: f64 = WING_MASS * MEAN_CHORD * MEAN_CHORD / 12.0
    + 4.0 * ROTOR_MASS * (ROTOR_X * ROTOR_X + ROTOR_Z * ROTOR_Z)
    + BODY_MASS * (BODY_LENGTH * BODY_LENGTH + BODY_WIDTH * BODY_WIDTH) / 12.0;
/// Yaw inertia J_zz, kg·m²: wing `m (b² + c̄²)/12` = 0.0361, rotors `4 m_r (x² + y²)` = 0.0397,
/// box `m (l² + w²)/12` = 0.0069 → 0.083.
pub const INERTIA_ZZ: f64 = WING_MASS * (SPAN * SPAN + MEAN_CHORD * MEAN_CHORD) / 12.0
    + 4.0 * ROTOR_MASS * (ROTOR_X * ROTOR_X + ROTOR_Y * ROTOR_Y)
    + BODY_MASS * (BODY_LENGTH * BODY_LENGTH + BODY_WIDTH * BODY_WIDTH) / 12.0;

/// Inertia matrix about the centre of gravity in body axes, kg·m². The products of inertia
/// are zero: the layout is symmetric about the x–z plane (J_xy = J_yz = 0) and, with rotors
/// at ±z and the wing in the x–y plane through the CG, about the x–y plane too (J_xz = 0).
pub fn inertia() -> Matrix3<f64> {
    Matrix3::from_diagonal(&nalgebra::Vector3::new(INERTIA_XX, INERTIA_YY, INERTIA_ZZ))
}

// ---------------------------------------------------------------------------------------------
// Propulsion: four T-MOTOR MN5006 KV450 with APC 13×10 (E) propellers (Lu et al. §8.1)
// ---------------------------------------------------------------------------------------------
//
// Two models use these numbers (`propulsion`): the "ideal" first-order lag with `T = k_f ω²`,
// and the physical "motor_propeller" model (DC motor on a 6S pack driving the APC 13×10E in
// axial flow).
//
// The ideal model's coefficients come from APC's own static performance data for the 13×10E
// (APC performance file `PER3_13x10E.dat`, apcprop.com "Technical Information → Performance
// Data", the V = 0 row at 6000 rpm: 15.846 N, 213.963 W; over 3000–7000 rpm the tabulated
// C_T = 0.1097–0.1107 and C_P = 0.0476–0.0451, so `T = k_f ω²` holds within ±0.5 % and
// `Q = k_m ω²` within ±3 %). Its full throttle is *defined* by the paper's linear throttle map
// `thr = k_T a_T`, `k_T = thr_h / 9.81`: throttle is the fraction of full thrust, so hover at
// 43 % means full thrust is `m g / 0.43` (5577 rpm).
//
// The physical model needs no such definition: with the motor constants below, the 6S pack
// voltage [`SUPPLY_VOLTAGE`] is the one at which the motor holds the hover thrust at 43 %
// throttle. On 4S the same motor would need 58–66 % (full-throttle static thrust 2.1 × the
// weight), so 43 % fits a 6S pack only, and there the thrust is strongly non-linear in the
// throttle (4.2 × the weight at full throttle instead of the linear map's 2.3).

/// Propeller diameter, m (APC 13×10: 13 in).
pub const PROPELLER_DIAMETER: f64 = 13.0 * 0.0254;
/// Reference rotor speed of the APC static data point, rad/s (6000 rpm).
pub const ROTOR_REFERENCE_SPEED: f64 = 6000.0 * std::f64::consts::TAU / 60.0;
/// Static thrust of one APC 13×10E at 6000 rpm, N (APC `PER3_13x10E.dat`).
pub const ROTOR_REFERENCE_THRUST: f64 = 15.846;
/// Shaft power of one APC 13×10E at 6000 rpm, static, W (APC `PER3_13x10E.dat`).
pub const ROTOR_REFERENCE_POWER: f64 = 213.963;
/// Rotor thrust coefficient k_f in `T = k_f ω²`, N·s²/rad²: 15.846 / 628.32² = 4.014e-5.
pub const ROTOR_THRUST_COEFFICIENT: f64 =
    ROTOR_REFERENCE_THRUST / (ROTOR_REFERENCE_SPEED * ROTOR_REFERENCE_SPEED);
/// Rotor drag-torque coefficient k_m in `Q = k_m ω²`, N·m·s²/rad²: `Q = P/ω`, so
/// 213.963 / 628.32³ = 8.626e-7; k_m/k_f = 0.0215 m (= C_P D / (2π C_T)).
pub const ROTOR_TORQUE_COEFFICIENT: f64 =
    ROTOR_REFERENCE_POWER / (ROTOR_REFERENCE_SPEED * ROTOR_REFERENCE_SPEED * ROTOR_REFERENCE_SPEED);
/// Full-throttle thrust of one rotor, N: `m g / (4 thr_h)` = 23.544 / 1.72 = 13.688 (the
/// paper's linear throttle map with hover at 43 %). The rotor speed that gives it,
/// `sqrt(T_max / k_f)` = 584.0 rad/s = 5577 rpm, is `propulsion::PropulsionParams::honghu()`'s
/// `max_rotor_speed`.
pub const ROTOR_MAX_THRUST: f64 = MASS * GRAVITY / (4.0 * HOVER_THROTTLE);
/// Motor speed constant, rpm/V (T-MOTOR MN5006 KV450).
pub const MOTOR_KV: f64 = 450.0;
/// Motor + ESC speed time constant, s, in the "nominal" disturbance profile (ARCHITECTURE.md §10).
pub const MOTOR_TIME_CONSTANT: f64 = 0.030;
/// Motor time constant of the "ideal" profile, s (ARCHITECTURE.md §10).
pub const MOTOR_TIME_CONSTANT_IDEAL: f64 = 0.005;
/// Rate-loop sample period, s (Lu et al. §8.1: 400 Hz; the "nominal" profile, ARCHITECTURE.md §10).
pub const RATE_LOOP_PERIOD: f64 = 1.0 / 400.0;
/// Rate-loop sample period of the "ideal" profile, s (1 kHz; ARCHITECTURE.md §10).
pub const RATE_LOOP_PERIOD_IDEAL: f64 = 1.0 / 1000.0;

// ---------------------------------------------------------------------------------------------
// Physical propulsion model: APC 13×10E in axial flow, MN5006 KV450 on 6S
// ---------------------------------------------------------------------------------------------

/// Reference diameter of the APC 13×10E coefficients, m: 12.95 in. APC's geometry file
/// `13x10E-PERF.PE0` gives `RADIUS: 6.47` (last station 6.475 in), and only with D = 12.95 in
/// do the thrust and the power columns of `PER3_13x10E.dat` give the same density from the
/// tabulated C_T and C_P (ρ = 1.2262 from thrust, 1.2267 from power; with 13.00 in they would
/// disagree, 1.2074 against 1.2032). The advance ratio column uses the same D (the 6000 rpm
/// zero-thrust row: 68.30 mph / (100 rev/s · 0.9283) = 0.3289 m).
pub const APC_13X10E_DIAMETER: f64 = 12.95 * 0.0254;
/// Density at which APC computed `PER3_13x10E.dat`, kg/m³ (0.00238 slug/ft³, implied by the
/// SI columns as above). The model uses the unit's air density instead; at ISA 1.225 the
/// thrust is 0.12 % below APC's newtons.
pub const APC_DATA_AIR_DENSITY: f64 = 1.2265;

/// APC 13×10E in axial flow: `[J, C_T, C_P]` with `J = V/(nD)`, `C_T = T/(ρ n² D⁴)`,
/// `C_P = P/(ρ n³ D⁵)` (n in rev/s, D = [`APC_13X10E_DIAMETER`]): all 30 rows of the 6000 rpm
/// block of APC's `PER3_13x10E.dat`, file header `v2022-0915`, simulation date 09/22/2022
/// (SHA-256 `b834c834…9f59e3f`; apcprop.com "Technical Information → Performance Data"). APC
/// computes these with its blade-element code and airfoil polars; they are not a wind-tunnel
/// measurement. The file stops at zero thrust (J = 0.9283) at every rpm. Between 3000 and
/// 12 000 rpm the coefficients change by ≤ 1 % (static C_T 0.1097–0.1128, zero-thrust J
/// 0.925–0.929), and Hong Hu turns 3700 rpm in hover and ≤ 7500 rpm at full throttle, so one
/// block serves the whole envelope (the tests compare with the 4000 and 8000 rpm blocks).
pub const APC_13X10E: [[f64; 3]; 30] = [
    [0.0000, 0.1104, 0.0453],
    [0.0320, 0.1096, 0.0463],
    [0.0640, 0.1087, 0.0474],
    [0.0960, 0.1076, 0.0485],
    [0.1280, 0.1065, 0.0495],
    [0.1600, 0.1051, 0.0506],
    [0.1921, 0.1036, 0.0516],
    [0.2241, 0.1019, 0.0526],
    [0.2561, 0.0999, 0.0534],
    [0.2881, 0.0977, 0.0541],
    [0.3201, 0.0952, 0.0547],
    [0.3521, 0.0925, 0.0550],
    [0.3841, 0.0894, 0.0551],
    [0.4161, 0.0860, 0.0549],
    [0.4481, 0.0822, 0.0543],
    [0.4801, 0.0781, 0.0535],
    [0.5121, 0.0737, 0.0522],
    [0.5441, 0.0689, 0.0506],
    [0.5762, 0.0639, 0.0486],
    [0.6082, 0.0585, 0.0463],
    [0.6402, 0.0530, 0.0436],
    [0.6722, 0.0473, 0.0406],
    [0.7042, 0.0414, 0.0373],
    [0.7362, 0.0355, 0.0338],
    [0.7682, 0.0295, 0.0300],
    [0.8002, 0.0234, 0.0260],
    [0.8322, 0.0174, 0.0218],
    [0.8642, 0.0115, 0.0174],
    [0.8962, 0.0057, 0.0129],
    [0.9283, 0.0000, 0.0084],
];

/// Continuation of the APC curve past zero thrust into windmilling, `[J, C_T, C_P]`:
/// an *estimate*, not data. Blade-element strip theory with axial and swirl momentum and
/// Prandtl tip loss on the 37 chord/twist stations of APC's `13x10E-PERF.PE0` (2 blades,
/// R = 6.475 in, twist 54.3° at the root to 13.8° at the tip), section polar
/// `c_l = 6.0 (α + 4°)` clipped to [−0.6, 1.3], `c_d = 0.024 + 0.02 (c_l − 0.3)²` plus
/// `1.8 sin²(α − α_stall)` beyond stall, fitted to the APC 6000 rpm curve (within 0.003 in
/// C_T and C_P for 0 ≤ J ≤ 0.93). Why it is needed: at 18 m/s the prop is past zero thrust
/// below 3270 rpm, so every throttle reduction at cruise windmills. Uncertainty: set by the
/// negative-stall limit c_l,min (−0.4 … −0.8), negligible up to J = 1.1, ±30 % from J = 1.3;
/// no measured windmill data exist for this propeller. The propeller model shifts these
/// values by the estimate's misfit at the end of the data ([`PROPELLER_ESTIMATE_AT_DATA_END`])
/// so that the curve is continuous there, and beyond the last row continues
/// `C ∝ J²` (a stalled, nearly stopped rotor: thrust and torque ∝ ρ V² D², finite as n → 0;
/// the estimate gives C_T/J² = −0.021 … −0.024, C_P/J² = −0.016 … −0.020 for J = 3–6).
pub const APC_13X10E_WINDMILL_ESTIMATE: [[f64; 3]; 10] = [
    [0.95, -0.0030, 0.0039],
    [1.00, -0.0123, -0.0049],
    [1.05, -0.0219, -0.0145],
    [1.10, -0.0316, -0.0249],
    [1.20, -0.0508, -0.0474],
    [1.30, -0.0638, -0.0658],
    [1.40, -0.0705, -0.0781],
    [1.60, -0.0774, -0.0934],
    [2.00, -0.0966, -0.1191],
    [3.00, -0.1870, -0.1834],
];
/// The blade-element estimate at the last APC row (J = 0.928): `[J, C_T, C_P]`, against APC's
/// `[0.9283, 0.0000, 0.0084]`.
pub const PROPELLER_ESTIMATE_AT_DATA_END: [f64; 3] = [0.928, 0.0010, 0.0074];

/// Motor torque constant K_t = back-EMF constant K_e, N·m/A = V·s/rad: `60 / (2π · 450)` =
/// 0.02122 from the MN5006's KV = 450 rpm/V (T-MOTOR MN5006 KV450 data sheet, as copied in
/// the public motor database of `Setuav/PyThrust`, `data/motors/T-Motor_MN5006_KV450.json`).
/// T-MOTOR's store summary "0.55 N·m at 24.8 A" gives 0.0222 (4.5 % higher, includes
/// saturation and friction).
pub const MOTOR_TORQUE_CONSTANT: f64 = 60.0 / (std::f64::consts::TAU * MOTOR_KV);
/// Winding resistance of the MN5006 KV450, Ω (data sheet: 60 mΩ).
pub const MOTOR_WINDING_RESISTANCE: f64 = 0.060;
/// Total resistance of the motor circuit R_total (winding, ESC, wiring, battery internal
/// resistance and the ESC's maximum duty), Ω: 0.22, from T-MOTOR's own 100 % throttle test of
/// this motor on 6S (15×5 CF prop: 22.87 V, 26.28 A, 7682 rpm; back-EMF 7682 / 450 = 17.07 V,
/// so R = (22.87 − 17.07) / 26.28 = 0.22 Ω, 3.7 × the winding). An *effective* value; with the
/// 60 mΩ winding alone the model over-predicts the full-throttle speed (9000 rpm).
pub const MOTOR_RESISTANCE: f64 = 0.22;
/// No-load current I_0 of the MN5006 KV450, A (data sheet: 0.9 A at 22 V); friction and iron
/// losses as a constant torque `K_t I_0`.
pub const MOTOR_NO_LOAD_CURRENT: f64 = 0.9;
/// Current limit of the motor (and so of the ESC model), A (data sheet: 26 A peak for 180 s).
pub const MOTOR_CURRENT_LIMIT: f64 = 26.0;
/// Axial moment of inertia of one rotor, kg·m²: APC 13×10E 1.51e-4 (APC `13x10E-PERF.PE0`,
/// "MOMENT OF INERTIA (Kg-M**2) = 0.000151") plus the MN5006 bell, magnets and shaft,
/// *estimated* 2.3e-5 (≈ 36 g of magnet ring and back iron between r = 25.3 and 27.8 mm and an
/// 8 g end cap; not measured) → 1.74e-4 (±15 %). Electromechanical time constant at hover:
/// `J_r / (K_t²/R + 2Q/ω)` = 64 ms.
pub const ROTOR_INERTIA: f64 = 1.51e-4 + 2.3e-5;
/// Loaded voltage of the 6S LiPo pack, V: the value at which the model hovers at the paper's
/// 43 % throttle with the constants above (Lu et al. §8.1 give the throttle, not the pack).
/// Hover per rotor: 5.886 N at 3658 rpm (383.1 rad/s), Q = 0.1264 N·m, I = Q/K_t + I_0 =
/// 6.86 A, so `V_m = K_e ω + R I` = 8.130 + 1.509 = 9.639 V and `V_bat = 9.639 / 0.43` =
/// 22.42 V, 3.74 V per cell: a typical loaded 6S (4S cannot reach 43 %, see the propulsion
/// header above). The propulsion tests check the hover throttle from this value.
pub const SUPPLY_VOLTAGE: f64 = 22.42;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lift_slope_is_helmbold() {
        let k = AIRFOIL_LIFT_SLOPE / (std::f64::consts::PI * ASPECT_RATIO);
        let helmbold = AIRFOIL_LIFT_SLOPE / ((1.0 + k * k).sqrt() + k);
        assert!((helmbold - LIFT_SLOPE).abs() < 1e-12, "{helmbold}");
    }

    #[test]
    fn derived_numbers_match_their_comments() {
        assert!((WING_AREA - 0.1386).abs() < 1e-12);
        assert!((ASPECT_RATIO - 5.844).abs() < 0.001, "{ASPECT_RATIO}");
        assert!((BODY_MASS - 1.20).abs() < 1e-12);
        // C_D0 build-up: f = wing profile 0.012 S + 0.0156 m² of the other parts.
        let f = 0.012 * WING_AREA + 0.0038 + 0.0079 + 0.0030 + 0.0009;
        assert!((f - 0.0173).abs() < 0.00005, "{f}");
        assert!(
            (f / WING_AREA - ZERO_LIFT_DRAG).abs() < 0.001,
            "{}",
            f / WING_AREA
        );
        assert!((INERTIA_XX - 0.089).abs() < 0.001, "{INERTIA_XX}");
        assert!((INERTIA_YY - 0.034).abs() < 0.001, "{INERTIA_YY}");
        assert!((INERTIA_ZZ - 0.083).abs() < 0.001, "{INERTIA_ZZ}");
        assert!((SIDE_FORCE_SLOPE + 0.541).abs() < 0.001);
        assert!((SIDE_CROSS_FLOW - 0.537).abs() < 0.001);
        assert!((YAW_CROSS_FLOW - 0.029).abs() < 0.001);
        assert!((YAW_STIFFNESS - 0.034).abs() < 0.001, "{YAW_STIFFNESS}");
        assert!((ROLL_STIFFNESS + 0.037).abs() < 0.001, "{ROLL_STIFFNESS}");
        assert!((ROLL_DAMPING + 0.702).abs() < 0.001);
        assert!((PITCH_DAMPING + 0.527).abs() < 0.001);
        assert!((YAW_DAMPING + 0.055).abs() < 0.001, "{YAW_DAMPING}");
    }
}
