# Autopilot gains of pa34 identified by aqtg tune (format: aqtg-controllers(5)).
# Written by: aqtg tune -o aircraft/pa34/gains.yaml aircraft/pa34
kind: gains
aircraft: pa34
source: "aqtg tune 0.1.0, 2026-12-12: the thesis's cost J = int |y_step - 1| dt + int |y_impulse| dt on the linearised aircraft, NLopt DIRECT-L then BOBYQA, gain margin >= 6 dB, phase margin >= 45 deg, damping of the modes the loop moves >= 0.19 (or 80 % of the aircraft's own, if less), minimising the worst point of the map"
notes: "design point: cruise; map: climb, cruise, approach"
loops:
  ias_column:
    kp: 0.298729
    ki: 0.0105504
    kd: 0.228705
    error_unit: m/s
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 30 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 30 s
      worst_cost: 2.721 s
      design_optimum: {kp: 0.388669, ki: 0.00727442, kd: 0.343999}
      map:
        - {point: "climb", cost_s: 2.335, stable: true, gain_margin_db: 8.339, phase_margin_deg: 45.09, damping: 0.232, damping_required: 0.19, overshoot_percent: 9.028, settling_s: 4.785}
        - {point: "cruise", cost_s: 2.721, stable: true, gain_margin_db: 12.53, phase_margin_deg: 58.31, damping: 0.3498, damping_required: 0.19, overshoot_percent: 14.67, settling_s: 5.16}
        - {point: "approach", cost_s: 2.581, stable: true, gain_margin_db: 10.22, phase_margin_deg: 60.72, damping: 0.2826, damping_required: 0.19, overshoot_percent: 9.232, settling_s: 4.89}
  phi_wheel:
    kp: 11.4578
    ki: 0.213538
    kd: 2.75224
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 10 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 10 s
      worst_cost: 1.627 s
      design_optimum: {kp: 11.4543, ki: 0.213754, kd: 1.85222}
      map:
        - {point: "climb", cost_s: 1.627, stable: true, gain_margin_db: .inf, phase_margin_deg: 63.54, damping: 0.265, damping_required: 0.1562, overshoot_percent: 2.272, settling_s: 4.11}
        - {point: "cruise", cost_s: 1.405, stable: true, gain_margin_db: .inf, phase_margin_deg: 56.8, damping: 0.2205, damping_required: 0.1457, overshoot_percent: 0.5613, settling_s: 1.585}
        - {point: "approach", cost_s: 1.538, stable: true, gain_margin_db: .inf, phase_margin_deg: 62.16, damping: 0.2495, damping_required: 0.1422, overshoot_percent: 0.7872, settling_s: 2.38}
  psi_phi:
    kp: 1.241
    ki: 0
    kd: 0
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 30 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 30 s
      worst_cost: 7.645 s
      design_optimum: {kp: 3.94246, ki: 0, kd: 0}
      map:
        - {point: "climb", cost_s: 5.172, stable: true, gain_margin_db: 9.618, phase_margin_deg: 82.68, damping: 0.1895, damping_required: 0.19, overshoot_percent: 0, settling_s: 15.39}
        - {point: "cruise", cost_s: 7.645, stable: true, gain_margin_db: 17.21, phase_margin_deg: 83.92, damping: 0.2196, damping_required: 0.1764, overshoot_percent: 0, settling_s: 24.07}
        - {point: "approach", cost_s: 5.618, stable: true, gain_margin_db: 11.44, phase_margin_deg: 81.5, damping: 0.2121, damping_required: 0.19, overshoot_percent: 0, settling_s: 15.95}
  beta_pedal:
    kp: -11.3799
    ki: -7.67358
    kd: -4.54117
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 10 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 10 s
      worst_cost: 1.54 s
      design_optimum: {kp: -10.7564, ki: -11.4185, kd: -3.54202}
      map:
        - {point: "climb", cost_s: 1.54, stable: true, gain_margin_db: .inf, phase_margin_deg: 49.76, damping: 0.6478, damping_required: 0.19, overshoot_percent: 2.869, settling_s: 1.61}
        - {point: "cruise", cost_s: 1.54, stable: true, gain_margin_db: .inf, phase_margin_deg: 46.76, damping: 0.4839, damping_required: 0.19, overshoot_percent: 0, settling_s: 2.685}
        - {point: "approach", cost_s: 1.539, stable: true, gain_margin_db: .inf, phase_margin_deg: 50.58, damping: 0.6347, damping_required: 0.19, overshoot_percent: 0.001337, settling_s: 2.225}
  gamma_column:
    kp: -3.98477
    ki: -1.31233
    kd: -1.26112
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 20 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 20 s
      worst_cost: 3.002 s
      design_optimum: {kp: -5.25677, ki: -1.33328, kd: -0.856236}
      map:
        - {point: "climb", cost_s: 3.002, stable: true, gain_margin_db: 9.655, phase_margin_deg: 45.11, damping: 0.2214, damping_required: 0.19, overshoot_percent: 14.49, settling_s: .inf}
        - {point: "cruise", cost_s: 2.744, stable: true, gain_margin_db: 11.05, phase_margin_deg: 84.31, damping: 0.2565, damping_required: 0.19, overshoot_percent: 13.05, settling_s: .inf}
        - {point: "approach", cost_s: 3.002, stable: true, gain_margin_db: 11.65, phase_margin_deg: 66.91, damping: 0.2719, damping_required: 0.19, overshoot_percent: 11.79, settling_s: .inf}
  phi_pedal:
    kp: 0.254705
    ki: 0.0256606
    kd: 0.00207137
    error_unit: rad
    derivative_filter: 0.1 s
    source: "aqtg tune 0.1.0, 2026-12-12, designed at cruise (horizon 60 s), gains for the worst map point"
    tuning:
      design: "cruise"
      horizon: 60 s
      worst_cost: 5.683 s
      design_optimum: {kp: 0.367652, ki: 0.058847, kd: 0}
      map:
        - {point: "climb", cost_s: 5.683, stable: true, gain_margin_db: 11.89, phase_margin_deg: 62.94, damping: 0.1562, damping_required: 0.1562, overshoot_percent: 18.33, settling_s: 34.62}
        - {point: "cruise", cost_s: 4.664, stable: true, gain_margin_db: 13.75, phase_margin_deg: 70.67, damping: 0.1572, damping_required: 0.1457, overshoot_percent: 13.92, settling_s: 34.86}
        - {point: "approach", cost_s: 5.523, stable: true, gain_margin_db: 13.42, phase_margin_deg: 72.81, damping: 0.1509, damping_required: 0.1422, overshoot_percent: 14.72, settling_s: 40.56}
