# Autopilot gains of c172p identified by aqtg tune (format: aqtg-controllers(5)).
# Written by: aqtg tune -o aircraft/c172p/gains.yaml aircraft/c172p
kind: gains
aircraft: c172p
source: "aqtg tune 0.1.0, 2026-12-12: the thesis's cost J = int |y_step - 1| dt + int |y_impulse| dt on the linearised aircraft, NLopt DIRECT-L then BOBYQA, gain margin >= 6 dB, phase margin >= 45 deg, damping of the modes the loop moves >= 0.19 (or 80 % of the aircraft's own, if less), minimising the worst point of the map"
notes: "design point: cruise; map: climb, cruise, approach"
loops:
  ias_column:
    kp: 0.310239
    ki: 0.017388
    kd: 0.280103
    error_unit: m/s
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 30 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 30 s
      worst_cost: 2.438 s
      design_optimum: {kp: 0.346849, ki: 0.0179929, kd: 0.278926}
      map:
        - {point: "climb", cost_s: 2.375, stable: true, gain_margin_db: 6.02, phase_margin_deg: 64.18, damping: 0.2262, damping_required: 0.19, overshoot_percent: 7.66, settling_s: 5.01}
        - {point: "cruise", cost_s: 2.435, stable: true, gain_margin_db: 6.227, phase_margin_deg: 63.66, damping: 0.2245, damping_required: 0.1802, overshoot_percent: 8.21, settling_s: 5.19}
        - {point: "approach", cost_s: 2.438, stable: true, gain_margin_db: 6.335, phase_margin_deg: 58.75, damping: 0.2252, damping_required: 0.19, overshoot_percent: 6.165, settling_s: 4.74}
  phi_wheel:
    kp: 11.4591
    ki: 0.00319926
    kd: 1.69413
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 10 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 10 s
      worst_cost: 1.38 s
      design_optimum: {kp: 11.4591, ki: 0.0498119, kd: 1.65114}
      map:
        - {point: "climb", cost_s: 1.34, stable: true, gain_margin_db: 59.53, phase_margin_deg: 49.63, damping: 0.03595, damping_required: 0.0303, overshoot_percent: 1.393, settling_s: 1.48}
        - {point: "cruise", cost_s: 1.332, stable: true, gain_margin_db: .inf, phase_margin_deg: 47.91, damping: 0.07812, damping_required: 0.06362, overshoot_percent: 1.179, settling_s: 1.555}
        - {point: "approach", cost_s: 1.38, stable: true, gain_margin_db: .inf, phase_margin_deg: 51.07, damping: 0.07063, damping_required: 0.05826, overshoot_percent: 1.442, settling_s: 1.98}
  psi_phi:
    kp: 0.357697
    ki: 0
    kd: 0
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 30 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 30 s
      worst_cost: 13.67 s
      design_optimum: {kp: 0.414217, ki: 0, kd: 0}
      map:
        - {point: "climb", cost_s: 13.09, stable: true, gain_margin_db: 14.49, phase_margin_deg: 88.45, damping: 0.1872, damping_required: 0.1815, overshoot_percent: 0, settling_s: .inf}
        - {point: "cruise", cost_s: 13.67, stable: true, gain_margin_db: 14.64, phase_margin_deg: 88.5, damping: 0.1865, damping_required: 0.1802, overshoot_percent: 0, settling_s: .inf}
        - {point: "approach", cost_s: 12.08, stable: true, gain_margin_db: 12.82, phase_margin_deg: 87.25, damping: 0.1803, damping_required: 0.1806, overshoot_percent: 0, settling_s: .inf}
  beta_pedal:
    kp: -11.4472
    ki: -7.39063
    kd: -4.78671
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 10 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 10 s
      worst_cost: 1.517 s
      design_optimum: {kp: -11.4591, ki: -8.99866, kd: -4.55797}
      map:
        - {point: "climb", cost_s: 1.468, stable: true, gain_margin_db: .inf, phase_margin_deg: 57.55, damping: 0.03608, damping_required: 0.02876, overshoot_percent: 0, settling_s: 1.545}
        - {point: "cruise", cost_s: 1.517, stable: true, gain_margin_db: .inf, phase_margin_deg: 58.7, damping: 0.07822, damping_required: 0.0625, overshoot_percent: 0, settling_s: 2.08}
        - {point: "approach", cost_s: 1.517, stable: true, gain_margin_db: .inf, phase_margin_deg: 57.19, damping: 0.07085, damping_required: 0.0565, overshoot_percent: 2.174, settling_s: 1.51}
  gamma_column:
    kp: -4.50454
    ki: -2.6663
    kd: -1.22752
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 20 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 20 s
      worst_cost: 3.229 s
      design_optimum: {kp: -4.77052, ki: -2.70313, kd: -1.04906}
      map:
        - {point: "climb", cost_s: 2.952, stable: true, gain_margin_db: 6.317, phase_margin_deg: 56.91, damping: 0.1899, damping_required: 0.19, overshoot_percent: 17.26, settling_s: .inf}
        - {point: "cruise", cost_s: 2.882, stable: true, gain_margin_db: 6.487, phase_margin_deg: 58.78, damping: 0.2004, damping_required: 0.19, overshoot_percent: 18.39, settling_s: .inf}
        - {point: "approach", cost_s: 3.229, stable: true, gain_margin_db: 6.625, phase_margin_deg: 49.52, damping: 0.2016, damping_required: 0.19, overshoot_percent: 19.66, settling_s: .inf}
  phi_pedal:
    kp: 0.259408
    ki: 0.000828959
    kd: 0.000937151
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 60 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 60 s
      worst_cost: 6.506 s
      design_optimum: {kp: 0.326281, ki: 0.000661328, kd: 0.00472941}
      map:
        - {point: "climb", cost_s: 6.506, stable: true, gain_margin_db: 16.14, phase_margin_deg: 81.32, damping: 0.03777, damping_required: 0.0303, overshoot_percent: 1.766, settling_s: 31.41}
        - {point: "cruise", cost_s: 5.794, stable: true, gain_margin_db: 15.65, phase_margin_deg: 91.75, damping: 0.1472, damping_required: 0.1396, overshoot_percent: 1.414, settling_s: 29.16}
        - {point: "approach", cost_s: 6.05, stable: true, gain_margin_db: 13.69, phase_margin_deg: 91.27, damping: 0.1203, damping_required: 0.1203, overshoot_percent: 1.401, settling_s: 31.59}
