# Hold level flight at 80 m/s from a trimmed start (config/scenarios/paper_cruise*.yaml),
# for the paper's 5.3 disturbance runs (tools/plots/fig22_24.sh).
mission:
  name: hold_80
  start: {height_m: 100, speed_mps: 80, heading_deg: 0}
  legs:
    - {fly: {hold_s: 16}}
