# Barge section with two side tanks (ballast / anti-roll), model scale, in regular beam waves.
# A steady heeling moment (control.constant_wrench.mx) stands for an off-centre load that the
# ballast controller levels; the side tanks slosh at their own first mode (~1.1 s).
# Keys in docs/configuration.md. SI units, radians.

gravity: 9.80665
simulation: {duration: 60.0, time_step: 0.05}
output: {wave_probes_y: [0.0], interval: 0.05}

body:
  motion: free
  hull: {type: box, breadth: 3.0, draught: 0.6, depth: 1.2, bilge_radius: 0.0}
  mass: 1365.0              # dry; + 2 x 240 kg/m of liquid = rho B T = 1845 kg/m
  cog: [0.0, -0.1]
  roll_inertia: 1200.0
  damping: {roll_linear: 50.0, roll_quadratic: 0.0}

mooring: {sway_stiffness: 500.0, sway_damping: 200.0}
control:
  constant_wrench: {fy: 0.0, fz: 0.0, mx: 100.0}   # steady heeling moment [N m/m]
  # Ballast pumps, each a constant flow per unit length [m^2/s] over [start, stop) [s],
  # switched on and off by half-cosine ramps of `ramp` s (default 1; (0, 1e4]) that begin at
  # start and at stop, so the volume moved is exactly flow x (stop - start) [m^2/m]. A tank
  # whose calm-equivalent depth comes within 2 % of its side-wall top (bottom) refuses more
  # inflow (outflow): the pump stops, reported on stderr and in summary.json.
  #   ballast:  [{tank: NAME, flow: Q (+ fills, - empties; [-1e3, 1e3]), start, stop, ramp}]
  #             through the tank's bottom, to or from the sea
  #   transfer: [{from: NAME, to: NAME, flow: Q (>= 0; [0, 1e3]), start, stop, ramp}]
  #             the same volume leaves `from` and enters `to`
  # This transfer levels the heel from mx: 100 N m/m needs rho_l g dV dy = 100 with dy = 1.9 m,
  # dV = 100 / (1000 x 9.80665 x 1.9) = 5.367e-3 m^2/m = 0.001 m^2/s x 5.367 s, port -> starboard
  # (liquid moved towards +y heels the section to -roll).
  transfer:
    - {from: port, to: starboard, flow: 0.001, start: 10.0, stop: 15.367, ramp: 1.0}
coupling: {method: mode_decomposition}
outer_flow: {enabled: true, memory: mean_position, density: 1025.0}

tanks:
  - name: port
    position: [-0.95, -0.5]
    breadth: 0.8
    height: 1.0
    fill_depth: 0.3
    liquid_density: 1000.0
    dissipation: {damping_ratio: 0.02}
    probes_y: [0.0]
    numerics: {free_surface_nodes: 17}
  - name: starboard
    position: [0.95, -0.5]
    breadth: 0.8
    height: 1.0
    fill_depth: 0.3
    liquid_density: 1000.0
    dissipation: {damping_ratio: 0.02}
    probes_y: [0.0]
    numerics: {free_surface_nodes: 17}

waves: {type: regular, direction: 1, ramp_time: 9.0, height: 0.04, period: 1.8, phase: 0.0}
