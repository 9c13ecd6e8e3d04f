//! Physical constants, each with its source.

/// Earth's gravitational parameter μ [m³/s²]. EGM-96 / WGS-84 (NIMA TR8350.2, 3rd ed., Table 3.1
/// value for GM including the atmosphere), as specified for dragfleet.
pub const MU_EARTH_M3_S2: f64 = 3.986_004_418e14;

/// Earth's equatorial radius R_E [m]. WGS-84 semi-major axis (NIMA TR8350.2, Table 3.1).
pub const R_EARTH_M: f64 = 6_378_137.0;

/// Earth's rotation rate ω_E [rad/s]. WGS-84 nominal mean angular velocity (NIMA TR8350.2, Table 3.1),
/// used for the co-rotating atmosphere.
pub const OMEGA_EARTH_RAD_S: f64 = 7.292_115e-5;

/// Unnormalized zonal harmonic J2 (dimensionless). EGM-96: J_n = −C̄_n0 √(2n+1) with
/// C̄_20 = −4.841 653 717 36e-4 (Lemoine et al., NASA/TP-1998-206861).
pub const J2: f64 = 1.082_626_68e-3;

/// Unnormalized zonal harmonic J3, from EGM-96 C̄_30 = 9.571 612 070 934 73e-7 (J3 = −C̄_30 √7).
pub const J3: f64 = -2.532_410_518_567_722_5e-6;

/// Unnormalized zonal harmonic J4, from EGM-96 C̄_40 = 5.399 658 666 389 91e-7 (J4 = −C̄_40 √9).
pub const J4: f64 = -1.619_897_599_916_973_1e-6;

/// Unnormalized zonal harmonic J5, from EGM-96 C̄_50 = 6.867 029 137 366 81e-8 (J5 = −C̄_50 √11).
pub const J5: f64 = -2.277_535_907_308_361_8e-7;

/// Unnormalized zonal harmonic J6, from EGM-96 C̄_60 = −1.499 539 279 785 27e-7 (J6 = −C̄_60 √13).
pub const J6: f64 = 5.406_665_762_838_132e-7;

/// Zonal harmonics J2..J6 indexed by degree (index 0 and 1 unused), for the propagator.
pub const ZONAL_J: [f64; 7] = [0.0, 0.0, J2, J3, J4, J5, J6];

/// Seconds in one day (SI days of 86 400 s, used for reporting durations).
pub const SECONDS_PER_DAY: f64 = 86_400.0;

/// Mean Gregorian month [days] (365.2425 / 12), used only for reporting durations in months.
pub const DAYS_PER_MONTH: f64 = 365.2425 / 12.0;
