# SPDX-License-Identifier: MIT
# Coarse validation runs, labelled `validation`: each runs a tools/validate_*.py script at a coarse
# resolution and a short end time and passes when the script's own criterion holds (exit code 0).
# The full-resolution runs and their errors are in docs/validation.md.
# Every band below is taken from an analytic value, an experiment or a published result, stated as a
# fraction of that reference, with its source; none is centred on this code's output. Where the
# code misses an honest band the test asserts what it does meet and the tool reports (prints, does
# not assert) the metric that misses, with the reason in docs/validation.md.

set(MPSFSI_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3.11+ for tools/validate_*.py (matplotlib optional)")
if(NOT EXISTS ${MPSFSI_PYTHON})
  message(STATUS "validation tests skipped: ${MPSFSI_PYTHON} not found")
  return()
endif()
# Without matplotlib the scripts still run and check; they only skip the PNG.
execute_process(COMMAND ${MPSFSI_PYTHON} -c "import matplotlib" RESULT_VARIABLE mpsfsi_no_matplotlib
                OUTPUT_QUIET ERROR_QUIET)
set(mpsfsi_plot_arg)
if(NOT mpsfsi_no_matplotlib EQUAL 0)
  set(mpsfsi_plot_arg --no-plot)
endif()

# Dam break with wall pressure sensors (Lobovsky et al. 2014, H = 0.3 m) at l0 = 0.006 m (5 000 fluid
# particles, H / l0 = 50) to T = t sqrt(g/H) = 4.5 (past the impact, into the plateau), one thread
# (about 30-60 s; identical results with 2). Checks the time of first impact (filtered p / (rho g H)
# first >= 0.3) at the lowest usable sensor, S3 at this l0 (S1 at 3 mm lies inside the floor corner
# that l0 does not resolve; see the script), within 0.1 in T of the experiment's median curve
# (2.53). 0.1 in T (17 ms, 4 % of the arrival time) is twice the spread between the references:
# the delta-SPH of De Courcy 2024 reaches 0.3 at the same height 0.05 earlier (2.48), and at the
# lowest sensor 0.05 earlier too (2.38 against 2.43). A wrong gravity or length factor moves the
# impact by more than 0.3. Measured (GC + DS defaults): +0.030 at this l0, +0.043 at l0 = 0.005;
# at l0 = 0.01 the impact is +0.13 to +0.17 late (too coarse for a 30 mm sensor: 3 l0).
# Peak and plateau: reported against the Lobovsky median (S3 peak -9 %, plateau +20 % at this l0),
# NOT asserted: the experiment's 2.5-97.5 % percentile band that they must be held to is not in the
# reference data (only the median curves were digitised); the tool's --check-peak / --check-plateau
# assert it once pressure_sensor<N>_H300_p02.5.csv / _p97.5.csv are added, and fail until then.
add_test(NAME validation.dam_break_pressure_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_wall_pressure.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/dam_break_pressure_coarse
                 --set simulation.particle_spacing_m=0.006 --t-end 4.5 --threads 1
                 --sensor auto --tolerance 0.1 ${mpsfsi_plot_arg})
set_tests_properties(validation.dam_break_pressure_coarse PROPERTIES LABELS validation TIMEOUT 300)

# Hydrostatic tank, the example itself (1 m deep, l0 = 0.02 m, 2 500 fluid particles, 2 s, one
# thread, about 20-40 s): floor wall pressure within 1 % of the analytic rho g H (benchmarks.md §7d:
# "below 1 % is the pass mark") and interior volume drift below 0.1 % of the analytic (constant)
# volume of an incompressible fluid (the issue's target). Measured: -0.70 % and -1.9e-5. A factor 2 in any PPE term or a wrong
# gravity sign misses the 1 % band by tens of per cent.
add_test(NAME validation.hydrostatic_tank
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_hydrostatic.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/hydrostatic_tank --threads 1
                 --tolerance 0.01 --volume-tolerance 1e-3 ${mpsfsi_plot_arg})
set_tests_properties(validation.hydrostatic_tank PROPERTIES LABELS validation TIMEOUT 300)

# Dam break front (Koshizuka & Oka 1996 geometry) at l0 = L/20 = 7.3 mm (800 fluid particles) to
# T = 3, one thread (a few seconds). Asserted: the RMS of Z against Koshizuka & Oka's published MPS
# result (the same 2D inviscid model) below 0.08 in Z = 2 % of the front position 4.0 that curve
# reaches at T = 2.94 (digitised curves carry 1-3 % of the plotted range); measured 0.046 (0.027 at
# 4 mm, 0.018 at 2 mm). Reported, not asserted: the distance outside the experimental band (KO 1996,
# Martin & Moyce 1952), target 0.1 in Z, measured 0.30: the 2D inviscid model's known limit, which
# the tool demonstrates on the published MPS curve itself (0.32 outside by the same metric; the
# experiments include the gate opening and bottom friction, docs/validation.md). Before: the band
# was asserted with a tolerance widened to 0.4. Halving gravity slows the front by a factor sqrt(2)
# in T and moves Z by about 0.8 at T = 2 (RMS against the MPS curve then far above 0.08).
add_test(NAME validation.dam_break_front_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_dam_break.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/dam_break_front_coarse --threads 1
                 --set simulation.particle_spacing_m=0.0073 "--set=domain.min_m=[-0.03,-0.03]"
                 "--set=domain.max_m=[0.62,0.6]" --tolerance 0.1 --experiment-band report
                 --mps-tolerance 0.08 ${mpsfsi_plot_arg})
set_tests_properties(validation.dam_break_front_coarse PROPERTIES LABELS validation TIMEOUT 300)

# ---- elastic solid (docs/solid.md) ----------------------------------------------------------------
# References: analytic (Euler-Bernoulli period T = 0.254 s and amplitude V_f c0 / omega of Gray et al.
# 2001's plate; P L^3 / (3 E I); q L^4 / (384 D)); the 3 % band is the literature's "period within
# 2-5 %" (benchmarks.md §6) and the issue's target.
# The three solid checks run at three coarse resolutions (h / l0 = 5, 7, 10) and test the value
# extrapolated to l0 -> 0 against the theory with the 3 % band, plus the error falling with l0. The
# extrapolation's order is measured from the three runs (tools/mpsfsi_tools.py richardson_three),
# not assumed, and must lie in 0.5-4 (the asymptotic range of a kernel method whose formal order is
# 1-2); its grid convergence index (Roache; Celik et al. 2008) is printed as the uncertainty of the
# finest run. Before issue 16 they ran h / l0 = 5 and 10 and assumed order 2. The finest-resolution
# figures (3 % met at h / l0 = 20) are in docs/validation.md.

# Oscillating plate (Gray et al. 2001), H / l0 = 5, 7 and 10, 0.6 s (2.4 periods), plus H / l0 = 7
# without hourglass control, one thread (about 30 s). Measured: period extrapolated +1.02 % (order
# 1.82, GCI of the finest run 3.9 %), amplitude -0.50 % (order 2.02); hourglass shift -0.61 %
# (< 1 %). The Timoshenko beam, which includes shear and rotary inertia, is +0.7 % above
# Euler-Bernoulli. Mixing up plane strain and plane stress moves T by 8 %, a factor 2 in E by 41 %.
add_test(NAME validation.oscillating_plate_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_oscillating_plate.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/oscillating_plate_coarse --threads 1
                 --h-over-l0 5 7 10 --criterion extrapolated --tolerance 0.03 --amplitude-tolerance 0.03
                 --hourglass-check ${mpsfsi_plot_arg})
set_tests_properties(validation.oscillating_plate_coarse PROPERTIES LABELS validation TIMEOUT 300)

# Cantilever under a tip load, h / l0 = 5, 7 and 10, dynamic relaxation to 1.2 s, one thread (about
# 10 s). Measured: errors +19.3 / +10.2 / +5.5 %, extrapolated tip deflection +1.02 % against
# P L^3 / (3 E I) (+0.24 % against Timoshenko), measured order 2.04; plane strain instead of plane
# stress would give -9 %.
add_test(NAME validation.cantilever_static_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_cantilever.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/cantilever_static_coarse --threads 1
                 --h-over-l0 5 7 10 --criterion extrapolated --tolerance 0.03 ${mpsfsi_plot_arg})
set_tests_properties(validation.cantilever_static_coarse PROPERTIES LABELS validation TIMEOUT 300)

# Clamped-clamped plate under a uniform load (L / h = 40), h / l0 = 5, 7 and 10, dynamic relaxation
# to 1.5 s, one thread (about 70 s). Measured: errors +22.6 / +12.4 / +6.9 %, extrapolated mid-span
# deflection +1.58 % against q L^4 / (384 D) (+0.71 % against the shear-corrected value), measured
# order 1.99; a plane-stress D would give -9 %.
# The reference of the 3D clamped square plate (tools/mindlin_plate.py, the Reissner-Mindlin plate):
# its thin limit (a/h = 1000) must reproduce the Kirchhoff 0.001265 q a^4 / D within 0.5 % (a wrong
# factor in D, the load or the shear stiffness would not). About 6 s.
add_test(NAME validation.mindlin_plate_thin_limit
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/mindlin_plate.py --check)
set_tests_properties(validation.mindlin_plate_thin_limit PROPERTIES LABELS validation TIMEOUT 120)
add_test(NAME validation.clamped_plate_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_clamped_plate.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/clamped_plate_coarse --threads 1
                 --h-over-l0 5 7 10 --criterion extrapolated --tolerance 0.03 ${mpsfsi_plot_arg})
set_tests_properties(validation.clamped_plate_coarse PROPERTIES LABELS validation TIMEOUT 300)

# ---- fluid-solid coupling (docs/coupling.md) ------------------------------------------------------
# Elastic gate (Antoci et al. 2007) at the example's own l0 = 1.667 mm (3 particle layers across the
# gate, 5 040 fluid particles) to 0.4 s, one thread: about 6.5 min on an idle core (20 min measured
# at a load of 15 on the shared 2-core machine). The bands are the tool's defaults, all from the
# experiment and the published results (benchmarks.md §3, ../shared/data/antoci_gate/), stated as
# fractions of the experiment (dx_max 0.0464 m at 0.161 s):
#   dx_max 0.039-0.047 m = 0.84-1.01 x experiment (lower end: the lowest published particle result,
#     Ng 2020 0.0390 m; upper end: the experiment);
#   t(dx_max) 0.11-0.16 s = 0.68-0.99 x experiment (the published particle results peak at
#     0.115-0.120 s, 25-29 % before the experiment, less 5 ms; upper end: the experiment). The
#     experiment's own peak time is known to about +-0.02 s (sampled every 0.04 s). This method, like
#     every published particle result, misses the experiment's 0.16 s: measured 0.126 s (-22 %);
#   RMS of dx - experiment <= the largest RMS of a published particle result against the same points
#     (0.0108 m, Ng 2020; 23 % of the experimental dx_max), computed by the tool from the data.
# Measured (2026-12-21, main at ede60bc + the §1 changes then in progress): dx_max 0.0428 m (-7.8 %)
# at 0.126 s, RMS 0.0063 m (13.6 %). Before: 2 layers (l0 = 2.5 mm) with a band centred on this code's
# own 0.041 m (+-25 %); 2 layers do not reach the reference band (0.0356 m, RMS 0.0131 m > 0.0108 m),
# so the test now runs the resolution the example uses. The staggered scheme
# (coupling.sub_iterations_max = 1) fails at 0.16 s at this l0 (examples/elastic_gate/README.md).
add_test(NAME validation.elastic_gate
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_gate.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/elastic_gate --threads 1
                 --l0 0.00166667 ${mpsfsi_plot_arg})
set_tests_properties(validation.elastic_gate PROPERTIES LABELS "validation;long" TIMEOUT 2400)

# 1D water hammer (tests/validation/water_hammer_{2d,3d}.toml; tools/validate_water_hammer.py): a rigid
# plate hits still water at 1 m/s, periodic sides, no gravity. The projection PPE with the incremental
# compressibility of the wedge scenes must give Joukowsky's rho c V = 1.50 MPa under the plate (mean over
# 0.3-1.2 ms, before the floor's reflection is back) within 2 %, in 2D and in 3D (a column 8 l0 x 8 l0),
# at l0 = 20 mm (about 5 s + 30 s, one thread). Measured +0.6 % (2D) and +0.5 % (3D); before the fix of
# the mixed source's density target (fluid/ppe_source.hpp) the pressure grew behind the front, to
# 2.8 rho c V at 0.8 ms.
add_test(NAME validation.water_hammer
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_water_hammer.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/water_hammer --l0 0.02 --threads 1 ${mpsfsi_plot_arg})
set_tests_properties(validation.water_hammer PROPERTIES LABELS validation TIMEOUT 300)

# Solitary wave from a Goring piston (examples/waves/solitary_wave.toml; tools/validate_solitary_wave.py;
# issue 18): H = 0.0343 m on h = 0.114 m at h / l0 = 15 (10 000 particles, 6 800 steps, about 3 min on
# one thread). The crest's celerity between the gauges at 0.6 and 2.6 m within 2 % of the Boussinesq
# solitary wave's sqrt(g (h + H)) = 1.206 m/s (the issue's band), and the crest at 0.6 m within 10 % of
# the H the piston makes (Goring 1978): a wrong law, sign or stroke misses both by far. Measured -0.3 %
# and +2.0 %.
add_test(NAME validation.solitary_wave_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_solitary_wave.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/solitary_wave --h-over-l0 15 --threads 1
                 --height-tolerance 0.1 ${mpsfsi_plot_arg})
set_tests_properties(validation.solitary_wave_coarse PROPERTIES LABELS validation TIMEOUT 900)

# Rigid wedge entering still water at 30 m/s (deadrise 10 deg; examples/wedge/rigid.toml) at the
# scene's l0 = 10 mm (130 000 particles, 340 steps, one thread, about 2 min). Checks the keel pressure
# (mean p_A over 0.3-2 ms) within 10 % of Wagner's analytic (pi/2) rho V^2 / tan beta = 8.02 MPa
# (Wagner 1932; measured -3.5 %) and F / (rho V^3 t) over 0.5-2 ms within 10 % of 217.5, the modified
# Wagner pressure of Zhao & Faltinsen 1993 integrated to its zero (tools/wedge_theory.py [calc];
# measured 205.3, -5.6 %; +0.6 % and 219.4 before the density-target fix of docs/fluid.md §5). 10 % separates the two theories: Wagner's flat-plate 249 is +14.5 % of
# 217.5. The similarity solution's own force coefficient (Dobrovol'skaya 1969; Zhao & Faltinsen 1993
# Table 1) was searched for and not found; only its Cp_max (77.85) is used (tools/wedge_theory.py).
# The default absolute compressibility gives about 74 and a factor 2 in the coupling force 430: both fail.
add_test(NAME validation.wedge_rigid_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_wedge.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/wedge_coarse --material rigid --l0 0.01 --threads 1
                 --check keel_plateau=0.1 --check force_coef_mod=0.1 ${mpsfsi_plot_arg})
set_tests_properties(validation.wedge_rigid_coarse PROPERTIES LABELS validation TIMEOUT 600)

# tools/wedge_beam.py --self-test: the beam estimate that tools/validate_wedge.py compares the steel and
# tin wedges with (docs/coupling.md §8.1). Pure numpy, no simulation (about 1-3 min): the modal sum
# reproduces q L^4 / (384 D) to 1e-4, f1 and the static deflections of benchmarks.md §1, the load
# integrates to the modified-Wagner force 217.5, the flat-plate added mass rho pi c^2 / 2, convergence
# in modes, step and grid, and the calibration: the aluminium model within 6 % of the published
# analytic curve over 0.4-2.2 ms (measured 5.1 %; w_B(2.2 ms) 11.35 mm against 11.1 mm).
add_test(NAME validation.wedge_beam_self_test
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/wedge_beam.py --self-test)
set_tests_properties(validation.wedge_beam_self_test PROPERTIES LABELS validation TIMEOUT 600)

# tools/validate_wedge.py --self-test: the sensor model that the p_C peak is compared through
# (docs/coupling.md §4b) on patterns with a known disk mean (uniform, half wet, linear) and the
# limit of a small sensor (the point peaks: semi-analytical 29.2 MPa, modified Wagner 36.2 MPa).
# Pure Python, no simulation (under a second).
add_test(NAME validation.wedge_sensor_self_test
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_wedge.py --self-test)
set_tests_properties(validation.wedge_sensor_self_test PROPERTIES LABELS validation TIMEOUT 120)

# Steel and tin wedges: no CTest. They are compared with the beam estimate above (band 20 % of it:
# 15 % published aluminium spread + 5 % beam-model error on aluminium) in docs/validation.md at the
# finest l0 (steel +0.9 %, tin -13.3 % at 5 mm, since the density-target fix); at l0 = 10 mm steel is +18.6 %, because bending
# is about 20 % too compliant at 4 layers across the panel (docs/solid.md), and the 6.67 mm runs
# (steel +5.4 %, tin -12.7 %) take 10-20 min each: too long for this label.

# Aluminium wedge (examples/wedge/aluminium.toml, the README's main example) at l0 = 10 mm (4 layers
# across the panel, one thread, about 2-3 min). Checks the keel plateau against the semi-analytical
# hydroelastic p_A curve (../shared/data/elastic_wedge_water_entry/pressure_A_analytical.csv, window
# mean over 0.3-2 ms, 6.41 MPa; measured -2.6 %) within 15 % of it: the published SPH of Oger 2010 lies
# 12 % below (Khayyer 2018 26 % below), the rigid value 8.02 MPa +25 % above, so the band separates
# the hydroelastic drop from the rigid answer. And the mid-span deflection w_B(2.2 ms) within 15 % of
# the analytic 11.1 mm (deflection_B_analytical.csv): the spread of the published particle results
# about it (Fourey 2010 SPH-FEM 10.6 mm = -4.5 %, Li 2015 SPH-FEM 9.4 mm = -15 %). Measured 10.86 mm
# (-2.1 %) and the keel -2.6 % at this l0; 10.08 / 9.69 mm (-9.2 / -12.7 %) at 6.67 / 5 mm since the
# density-target fix (docs/fluid.md §5; before it 11.31 / 10.58 / 10.37 mm). Before: 25 %.
add_test(NAME validation.wedge_aluminium_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_wedge.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/wedge_coarse --material aluminium --l0 0.01 --threads 1
                 --check keel_plateau=0.15 --check wB=0.15 ${mpsfsi_plot_arg})
set_tests_properties(validation.wedge_aluminium_coarse PROPERTIES LABELS validation TIMEOUT 600)

# tools/study.py on the smallest study (oscillating plate, H / l0 = 4 and 5, two models, 0.3 s; a few
# seconds): it must run every (model, resolution), find each script's error metric and write the CSV
# and Markdown (docs/validation.md is not touched without --update-docs).
add_test(NAME validation.study_smoke
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/study.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/study_smoke.toml --binary $<TARGET_FILE:mpsfsi_app>)
set_tests_properties(validation.study_smoke PROPERTIES LABELS validation TIMEOUT 300)

# ---- stability suite (docs/stability.md), the coarse subset ---------------------------------------
# tools/stability.py --ctest: one aluminium wedge at the default time-step factors (l0 = 20 mm), the
# 2-layer plate under a dam-break surge to 0.3 s (no fluid particle crosses it), the still tank for
# 5e3 steps, a free elastic block for 100 periods (energy drift < 1e-3, momenta to round-off), the
# still tank from a lattice perturbed by 0.3 l0, the fast unstable inputs (fluid C = 1, solid
# S = 5.75, nu -> 0.5 and the 100 m/s wedge with the nominal step pinned: each must stop with exit
# code 3 and name the limit it breaks, health.max_courant_number or health.max_solid_step_ratio; an
# unstable input that merely finishes fails the test), and the plate-floor scenes to 0.2 s (a light
# and a heavy elastic plate under still water and under a dam break, default time step with step
# rejection and retry: each must finish; tests/stability/plate_floor.toml). About 5 min on one thread.
add_test(NAME validation.stability_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/stability.py --ctest
                 --binary $<TARGET_FILE:mpsfsi_app> --out-root ${CMAKE_CURRENT_BINARY_DIR}/stability_coarse)
set_tests_properties(validation.stability_coarse PROPERTIES LABELS validation TIMEOUT 900)
# The pass conditions of the unstable inputs on made-up runs (no binary, a second): an input beyond
# its limit that finishes, or that another check stops, is a failure.
add_test(NAME validation.stability_verdicts
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/stability.py --self-test)
set_tests_properties(validation.stability_verdicts PROPERTIES LABELS "unit;validation" TIMEOUT 60)

# Periodic boundaries (issue 17): a 2D section run as a thin 3D slab, periodic across it, must
# reproduce the 2D result at the same l0 (only the kernel's dimension differs).
# - The dam break (tests/validation/dam_break_periodic_slab.toml, 8 l0 = 64 mm thick, 5 184 fluid
#   particles, T <= 3): RMS(Z_slab - Z_2D) <= 0.05 in Z, 1.7 % of the 3 L the front travels and a
#   quarter of the spread between the experiments (Martin & Moyce's two column sizes differ by
#   0.2 in Z at T = 2.5). Measured 0.038 (the slab 0.026 behind on average). About 1 min.
# - The oscillating plate (tests/validation/oscillating_plate_periodic_slab.toml, H/l0 = 5, 8 l0
#   thick): the period within 2 % of the 2D plane-strain run. Bonds that failed across the periodic
#   face would leave a free-sided plate that bends as a beam, 8.2 % shorter in period
#   (sqrt(1 - nu^2), nu = 0.3975): the band is a quarter of that. Measured +1.0 %. About 1 min.
add_test(NAME validation.periodic_slab_dam_break
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_dam_break.py
                 --binary $<TARGET_FILE:mpsfsi_app> --scene ${PROJECT_SOURCE_DIR}/tests/validation/dam_break_periodic_slab.toml
                 --out ${CMAKE_BINARY_DIR}/validation/periodic_slab_dam_break --threads 1 --compare-2d
                 --tolerance-2d 0.05 --experiment-band report ${mpsfsi_plot_arg})
set_tests_properties(validation.periodic_slab_dam_break PROPERTIES LABELS validation TIMEOUT 600)
add_test(NAME validation.periodic_slab_oscillating_plate
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_oscillating_plate.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --scene ${PROJECT_SOURCE_DIR}/tests/validation/oscillating_plate_periodic_slab.toml
                 --out ${CMAKE_BINARY_DIR}/validation/periodic_slab_oscillating_plate --threads 1 --h-over-l0 5
                 --compare-2d 0.02 ${mpsfsi_plot_arg})
set_tests_properties(validation.periodic_slab_oscillating_plate PROPERTIES LABELS validation TIMEOUT 600)

# A rigid box released in still water, free in heave (examples/floating/floating_box.toml;
# tools/validate_floating_box.py; issue 19): the box of Ren et al. 2015 (0.3 x 0.2 m, 500 kg/m3) in
# water 0.4 m deep, released 20 % above its draft, at l0 = 10 mm over 1.8 s (18 000 particles, about
# 3-4 min on one thread: the coupling converged to 1e-4, about 3 passes per step). Archimedes' draft
# (rho_b / rho_w) H = 0.10 m plus the boundary's hydrostatic offset (between l0/2 and l0: the free
# surface's and the body's first rows) within 1 %: a density 5 % off, a wrong force sum or sign misses
# by far; and the heave period in 0.829-0.936 s (C33 = 0.6-1.0, Vugts 1968). Measured: draft 0.1093 m
# (offset 0.93 l0), period 0.915 s.
add_test(NAME validation.floating_box_coarse
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_floating_box.py
                 --binary $<TARGET_FILE:mpsfsi_app>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/floating_box --l0 0.01 --end-time 1.8 --threads 1
                 ${mpsfsi_plot_arg})
set_tests_properties(validation.floating_box_coarse PROPERTIES LABELS validation TIMEOUT 900)

# The spring-mounted structure of seed 003, dry (examples/debris/spring_structure_dry.toml;
# tools/validate_spring_structure.py; issue 19): a rigid 7.3 kg block on a spring-damper, 76 Hz and
# c = 150 N s/m, rings down (125 particles, 500 steps, a second). Its natural frequency within 1 % of
# sqrt(k/M)/2 pi (the issue's band) and its damping ratio within 5 % of c/(2 sqrt(kM)) = 0.0215: a
# wrong mass, stiffness or damper sign misses by far. Measured +0.09 % and +0.12 %.
add_test(NAME validation.spring_structure_dry
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_spring_structure.py
                 --binary $<TARGET_FILE:mpsfsi_app> --out ${CMAKE_CURRENT_BINARY_DIR}/spring_structure --threads 1
                 ${mpsfsi_plot_arg})
set_tests_properties(validation.spring_structure_dry PROPERTIES LABELS validation TIMEOUT 120)

# A tethered body swinging as a pendulum, dry (examples/debris/tethered_pendulum_dry.toml;
# tools/validate_pendulum.py; issue 19): a block on a stiff tether attached at its centre of mass,
# 1 m below the anchor, swinging by 0.1 rad (a second). Its period within 0.5 % of the simple
# pendulum's 2 pi sqrt(L/g) (1 + theta0^2/16): a wrong tether force, attachment or sign misses it by
# far. Measured -0.000 % (5e-7), the body's angle 5e-13 rad, the energy balance 6e-7 of the swing's.
add_test(NAME validation.tethered_pendulum_dry
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_pendulum.py
                 --binary $<TARGET_FILE:mpsfsi_app> --out ${CMAKE_CURRENT_BINARY_DIR}/pendulum --threads 1
                 ${mpsfsi_plot_arg})
set_tests_properties(validation.tethered_pendulum_dry PROPERTIES LABELS validation TIMEOUT 120)

# Contact between bodies, dry (examples/contact/; tools/validate_contact.py; issue 19): one particle
# of a rigid steel body (a sphere of diameter l0) hitting a steel wall at 0.5 m/s against Hertz's
# contact time and peak force (Johnson 1985 §11.4; 1 %, at two steps), its exit speed (0.1 %); an HDPE
# block dropped flat on the floor, each of its first three rebounds against the set e = 0.5 (2 %); a
# block on a slope with mu = 0.4 that stays at 15° (1e-3 l0) and slides at 30° with Coulomb's
# g (sin - mu cos) (1 %). A wrong stiffness, damping, friction cap or sign misses these by far.
# Measured: t_c +0.21 %, F_max -0.005 %, rebounds 0.4993 / 0.4979 / 0.4946, slide +0.000 %.
add_test(NAME validation.contact_dry
         COMMAND ${MPSFSI_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate_contact.py
                 --binary $<TARGET_FILE:mpsfsi_app> --out ${CMAKE_CURRENT_BINARY_DIR}/contact --threads 1
                 ${mpsfsi_plot_arg})
set_tests_properties(validation.contact_dry PROPERTIES LABELS validation TIMEOUT 120)
