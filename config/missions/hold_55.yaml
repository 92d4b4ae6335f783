# Hold level flight at 55 m/s from a trimmed start (config/scenarios/paper_cruise*.yaml),
# for the paper's 5.3 disturbance runs (tools/plots/fig22_24.sh).
mission:
  name: hold_55
  start: {height_m: 100, speed_mps: 55, heading_deg: 0}
  legs:
    - {fly: {hold_s: 16}}
