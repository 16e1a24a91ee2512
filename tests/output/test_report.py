#!/usr/bin/python3
"""The run report of scripts/plot_run.py (report.html) is what an engineer expects:
  - it opens (after the title and the intro) with "What to read first", the key results with
    their units, before the warnings and the full tables; a soil-only run gets a one-line note;
  - every number has its unit (no "?", the mark of a key without one) and 4 significant digits;
    a null says why, never "None"; a null rut_depth says results.rut_depth_missing;
  - the intro names the directory the run wrote (run.directory), and the scenario's
    output.directory is not shown as if it were that one;
  - --time beyond the run's end warns on stderr and in the report;
  - the figures' progress lines (stderr) appear without --quiet and not with it.

  - a run with several wheels gets a key table, a results table and an inputs table per wheel,
    named, and figures whose captions name each wheel (contacts.csv's body column, the energies
    of the wheels summed).

The run directories are synthetic, made here: the summary.json of three example runs (below, as
the program wrote them; run.directory set to the directory made here) with a history.csv of their
columns and, for the landing gear, a small fields.pvd; the gear run turned into a run with two
wheels (two_wheel_summary); no wheelsoil run is needed.

Usage: /usr/bin/python3 tests/output/test_report.py      (ctest: Report.UnitsAndKeyResults)
Exit status 0 when every check holds, 1 otherwise.
"""
import copy
import html
import json
import math
import pathlib
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = pathlib.Path(__file__).resolve().parents[2]
PLOT_RUN = ROOT / "scripts" / "plot_run.py"

# The summary.json of the three example runs, as `wheelsoil` wrote them (run.directory replaced).
# `wheelsoil run scenarios/landing-gear-367-80.toml`
GEAR_SUMMARY = json.loads(
    "{\"derived\":{\"c_d\":99.43635429903048,\"c_s\":41.209417395313565,\"dt\":0.0001854410678731622,\"elements\":7"
    "92,\"nodes\":890,\"relaxation_time\":0.7142857142857144,\"relaxed_modulus\":5515805.834534689,\"soil_mass_p"
    "er_width\":10862.96666111995,\"stable_dt\":0.0005037221265977928},\"inputs\":{\"boundaries\":{\"bottom\":\"tra"
    "nsmitting\",\"firm_base_depth\":3.0,\"front\":\"transmitting\",\"rear\":\"transmitting\",\"surface\":\"free\",\"tran"
    "smitting\":\"second-order\"},\"contact\":{\"adhesion\":0.0,\"centripetal\":true,\"friction\":0.33,\"law\":\"mohr-c"
    "oulomb\",\"max_iterations\":50},\"domain\":{\"depth\":1.2192,\"length\":7.315200000000001,\"nodes_x\":89,\"nodes"
    "_y\":10,\"packing_x\":0.0,\"packing_y\":2.7,\"refine\":1},\"gear\":{\"horizontal_force\":0.0,\"lift_factor\":1.0,"
    "\"sprung_mass\":13600.0,\"strut\":{\"air_pressure\":4400000.0,\"air_volume\":0.0072900000000000005,\"discharg"
    "e_coefficient\":0.69,\"end_stop_stiffness\":100000000.0,\"hydraulic_area\":0.01154,\"oil_density\":800.0,\"o"
    "rifice_area\":0.00019099999999999998,\"piston_area\":0.01154,\"polytropic_exponent\":1.0,\"stroke\":0.5}},\""
    "meta\":{\"title\":\"707-class main-gear tire on its oleo strut landing on soil A at 42.4 m/s, 10 ft/s si"
    "nk rate\"},\"output\":{\"directory\":\"out/landing-gear-367-80\",\"figures\":true,\"history_every\":1,\"probes\":"
    "[],\"snapshot_times\":[0.02,0.06],\"vtk\":true,\"vtk_encoding\":\"raw\"},\"soil\":{\"E2\":11031611.669069378,\"E2"
    "_over_E1\":1.0,\"E2_over_eta1\":0.7,\"damping\":0.0,\"density\":1218.0,\"initial_stress\":\"geostatic\",\"model\""
    ":\"sls\",\"poisson\":0.185,\"shear_modulus\":2068427.1879505082,\"unloading_ratio\":1.0},\"solver\":{\"beta\":0."
    "0,\"end_time\":0.12,\"gamma\":0.5,\"gravity\":9.81,\"hourglass\":\"flanagan-belytschko\",\"hourglass_strength\":"
    "0.1,\"integrator\":\"central-difference\",\"kinematics\":\"updated-lagrangian\",\"max_steps\":10000000,\"mesh_m"
    "otion\":\"lagrangian\",\"residual_force\":true,\"safety\":0.5},\"wheel\":{\"angle\":0.07173303225696695,\"enable"
    "d\":true,\"inertia\":20.0,\"load\":[0.0,0.0],\"mass\":80.0,\"motion\":\"gear\",\"omega\":0.0,\"radius\":0.584199999"
    "9999999,\"slip\":0.0,\"speed\":42.4,\"torque\":0.0,\"touchdown_x\":0.9144000000000001,\"width\":0.4064}},\"prog"
    "ram\":{\"name\":\"wheelsoil\",\"version\":\"0.2.0\"},\"results\":{\"bottom_settlement\":0.01478245330268184,\"bott"
    "om_settlement_rate\":-0.08173450903295126,\"end_reason\":\"end time reached\",\"end_time\":0.12014827556065"
    "019,\"energy_balance_error\":1.2311747526883007e-16,\"final\":{\"drag_ratio\":0.16488354165637872,\"omega\":"
    "83.64334606358574,\"sinkage_ratio\":0.24462347884707958,\"time\":0.12014827556065019,\"vx_w\":41.730019476"
    "027756,\"vy_w\":0.2097282142040316,\"x_w\":5.963462957336295,\"y_w\":-0.44129096365753606},\"hourglass_ener"
    "gy_ratio\":0.052818039152777274,\"hourglass_stored_fraction\":1.064400321795574,\"hourglass_stored_ratio"
    "\":0.07075960158356179,\"hourglass_work_ratio\":0.0002985142500249887,\"initial_kinetic_energy\":30257574"
    ".803149603,\"max_aspect_ratio\":4.176744601521405,\"max_contact_nodes\":9,\"max_corner_angle\":130.9635278"
    "209494,\"max_edge_penetration\":0.0015615468551778422,\"max_stored_elastic_energy\":127649.79132207911,\""
    "max_strain_energy\":171010.67213132573,\"mean_drag_ratio\":0.4762516531645097,\"mean_drag_window\":[0.01,"
    "0.12014827556065019],\"mean_hourglass_load_share\":0.00933778174503817,\"min_corner_angle\":54.265644406"
    "69116,\"min_scaled_jacobian\":0.7551270479668483,\"peak_drag_ratio\":0.7958094485388455,\"peak_drag_ratio"
    "_filtered\":0.7188923476524767,\"peak_hourglass_load_share_filtered\":0.01942093976092948,\"peak_load_fa"
    "ctor\":2.379270770663935,\"peak_load_factor_filtered\":1.3926795066520503,\"peak_sinkage\":0.142909036342"
    "46388,\"peak_sinkage_ratio\":0.24462347884707958,\"peak_stroke\":0.1644374294278071,\"peak_strut_force\":2"
    "47355.15137805085,\"peak_strut_force_filtered\":182032.96612574667,\"projection_work\":98.5401190876435,"
    "\"rut_depth\":0.00858937787804022,\"rut_stretch\":[1.4842354172710546,5.143716160431003],\"spin_up_time\":"
    "0.06294033100204287,\"steps\":555,\"t_max_edge_penetration\":0.001724614952773758,\"t_peak_drag\":0.059198"
    "95754739518,\"t_peak_drag_filtered\":0.05520832264999967,\"t_peak_sinkage\":0.12014827556065019,\"t_peak_"
    "stroke\":0.12014827556065019,\"t_peak_strut_force\":0.10692224208008924,\"touchdown_duration\":0.10292036"
    "892140313,\"touchdown_impulse\":147.99336562845414,\"touchdown_impulse_total\":60.144503791403764,\"touch"
    "down_vertical_impulse\":32127.83843405761,\"touchdown_vertical_impulse_total\":13056.753539601012,\"unse"
    "ttled_stick_slip_steps\":0},\"run\":{\"directory\":\"RUN_DIRECTORY\",\"element_updates_per_second\":13795919."
    "507482285,\"mesh_quality\":\"good\",\"status\":\"completed\",\"threads\":2,\"wall_seconds\":0.031861595,\"warning"
    "s\":[]},\"title\":\"707-class main-gear tire on its oleo strut landing on soil A at 42.4 m/s, 10 ft/s si"
    "nk rate\"}")

# `wheelsoil run scenarios/plastic-soil-a.toml --set solver.end_time=0.02`
PLASTIC_SUMMARY = json.loads(
    "{\"derived\":{\"c_d\":84.00257291490976,\"c_s\":41.209417395313565,\"dt\":0.00026163251510083447,\"elements\":"
    "396,\"initially_yielded_elements\":0.0,\"nodes\":450,\"relaxation_time\":0.7142857142857144,\"soil_mass_per"
    "_width\":5431.483330560017,\"stable_dt\":0.0005962069994341941},\"inputs\":{\"boundaries\":{\"bottom\":\"trans"
    "mitting\",\"firm_base_depth\":3.0,\"front\":\"transmitting\",\"rear\":\"transmitting\",\"surface\":\"free\",\"transm"
    "itting\":\"second-order\"},\"contact\":{\"adhesion\":0.0,\"centripetal\":true,\"friction\":0.33,\"law\":\"mohr-cou"
    "lomb\",\"max_iterations\":50},\"domain\":{\"depth\":1.2192,\"length\":3.6576000000000004,\"nodes_x\":45,\"nodes_"
    "y\":10,\"packing_x\":0.0,\"packing_y\":2.7,\"refine\":1},\"meta\":{\"title\":\"Boeing 367-80 main-gear tire land"
    "ing on plastic soil A (CI 80 psi, s_u = CI/15)\"},\"output\":{\"directory\":\"out/plastic-soil-a\",\"figures"
    "\":true,\"history_every\":1,\"probes\":[],\"snapshot_times\":[0.02],\"vtk\":true,\"vtk_encoding\":\"raw\"},\"soil\""
    ":{\"E2\":11031611.669069378,\"E2_over_E1\":1.0,\"E2_over_eta1\":0.7,\"cohesion\":36770.0,\"damping\":0.0,\"dens"
    "ity\":1218.0,\"dilation_angle\":0.0,\"friction_angle\":0.0,\"initial_stress\":\"geostatic\",\"model\":\"sls-mohr"
    "-coulomb\",\"poisson\":0.185,\"shear_modulus\":2068427.1879505082,\"tension_cutoff\":\"apex\",\"unloading_rati"
    "o\":1.0},\"solver\":{\"beta\":0.0,\"end_time\":0.02,\"gamma\":0.5,\"gravity\":9.81,\"hourglass\":\"last-harkness\","
    "\"hourglass_strength\":1.0,\"integrator\":\"central-difference\",\"kinematics\":\"small-strain\",\"max_steps\":1"
    "0000000,\"mesh_motion\":\"lagrangian\",\"residual_force\":true,\"safety\":0.5},\"wheel\":{\"angle\":0.2426007660"
    "272118,\"enabled\":true,\"inertia\":0.774031883320234,\"load\":[0.0,41368.461021922645],\"mass\":4.535923700"
    "000001,\"motion\":\"free\",\"omega\":0.0,\"radius\":0.5841999999999999,\"slip\":0.0,\"speed\":42.4688,\"torque\":0"
    ".0,\"touchdown_x\":0.9144000000000001,\"width\":0.4064}},\"program\":{\"name\":\"wheelsoil\",\"version\":\"0.2.0\""
    "},\"results\":{\"bottom_settlement\":0.0031720275693266466,\"bottom_settlement_rate\":0.5339322371299421,\""
    "end_reason\":\"end time reached\",\"end_time\":0.020247207269571046,\"energy_balance_error\":1.822770763827"
    "5145e-16,\"final\":{\"drag_ratio\":0.021661725918073138,\"omega\":6.487189763539245,\"sinkage_ratio\":0.1612"
    "5316417969843,\"time\":0.020247207269571046,\"vx_w\":4.993568525328227,\"vy_w\":4.149976050957509,\"x_w\":1."
    "2575710490401812,\"y_w\":-0.48999590148622013},\"hourglass_energy_ratio\":0.3506853005082097,\"hourglass_"
    "stored_ratio\":2.2983299442717247,\"hourglass_work_ratio\":0.15479951394964186,\"initial_kinetic_energy\""
    ":10065.191103496763,\"max_aspect_ratio\":3.8510369166036718,\"max_contact_nodes\":7,\"max_corner_angle\":1"
    "39.39648208283236,\"max_edge_penetration\":0.0021732685137042518,\"max_stored_elastic_energy\":1344.2663"
    "51716886,\"max_strain_energy\":8810.08586544818,\"mean_drag_ratio\":0.08150861965511845,\"mean_drag_windo"
    "w\":[0.01,0.020247207269571046],\"mean_hourglass_load_share\":0.0,\"min_corner_angle\":40.32057495797058,"
    "\"min_scaled_jacobian\":0.6470636125785741,\"peak_drag_ratio\":0.8084540075822347,\"peak_drag_ratio_filte"
    "red\":0.3332385506280643,\"peak_hourglass_load_share_filtered\":0.0,\"peak_sinkage\":0.09420409851377981,"
    "\"peak_sinkage_ratio\":0.16125316417969843,\"projection_work\":5.065119185699195,\"rut_depth\":null,\"steps"
    "\":76,\"t_max_edge_penetration\":0.0120682824873802,\"t_peak_drag\":0.0014076195613401982,\"t_peak_drag_fi"
    "ltered\":0.0027535120844168898,\"t_peak_sinkage\":0.020247207269571046,\"touchdown_duration\":null,\"touch"
    "down_impulse\":174.89144995018052,\"touchdown_impulse_total\":71.07588525975336,\"touchdown_vertical_imp"
    "ulse\":null,\"touchdown_vertical_impulse_total\":null,\"unsettled_stick_slip_steps\":0},\"run\":{\"directory"
    "\":\"RUN_DIRECTORY\",\"element_updates_per_second\":4027124.212348376,\"mesh_quality\":\"good\",\"status\":\"com"
    "pleted\",\"threads\":2,\"wall_seconds\":0.007473323,\"warnings\":[\"the soil's bottom is still sinking at th"
    "e end of the run (534 mm/s under the wheel's path over the last tenth of the run: 10.8 mm over a run"
    " as long, more than 10 % of the wheel's peak sinkage, 94.2 mm); the sinkage and the rut include that"
    " settlement: the firm base has not come to rest (a run too short for the static settlement, or a str"
    "atum deep below the domain: boundaries.firm_base_depth)\",\"hour-glass energy is 0.351 of the largest "
    "strain energy (solver.hourglass = \\\"last-harkness\\\"), above the 0.1 that explicit FE practice accept"
    "s: the results carry a spurious deformation mode; use solver.hourglass = \\\"flanagan-belytschko\\\" or "
    "a finer mesh (docs/reference-landing.md)\"]},\"title\":\"Boeing 367-80 main-gear tire landing on plastic"
    " soil A (CI 80 psi, s_u = CI/15)\"}")

# `wheelsoil run scenarios/wave-propagation.toml`
WAVE_SUMMARY = json.loads(
    "{\"derived\":{\"c_d\":99.43635429903048,\"c_s\":41.209417395313565,\"dt\":0.000501757145117296,\"elements\":12"
    "00,\"nodes\":1281,\"relaxation_time\":0.7142857142857144,\"relaxed_modulus\":5515805.834534689,\"soil_mass_"
    "per_width\":14616.000000000231,\"stable_dt\":0.0010056684067405986},\"inputs\":{\"boundaries\":{\"bottom\":\"t"
    "ransmitting\",\"firm_base_depth\":\"none\",\"front\":\"transmitting\",\"rear\":\"transmitting\",\"surface\":\"free\","
    "\"surface_load\":{\"pressure\":50000.0,\"t_end\":1.0,\"t_start\":0.0,\"x_max\":3.2,\"x_min\":2.8},\"transmitting\""
    ":\"second-order\"},\"contact\":{\"adhesion\":0.0,\"centripetal\":true,\"friction\":0.33,\"law\":\"mohr-coulomb\",\""
    "max_iterations\":50},\"domain\":{\"depth\":2.0,\"length\":6.0,\"nodes_x\":61,\"nodes_y\":21,\"packing_x\":0.0,\"pa"
    "cking_y\":0.0,\"refine\":1},\"meta\":{\"title\":\"Wave propagation from a strip load on soil A\"},\"output\":{\""
    "directory\":\"out/wave-propagation\",\"figures\":true,\"history_every\":1,\"probes\":[[3.0,0.0],[3.0,0.25],[3"
    ".0,0.5],[3.0,1.0],[3.0,1.5],[3.0,2.0]],\"snapshot_every\":0.01,\"snapshot_times\":[0.02],\"vtk\":true,\"vtk"
    "_encoding\":\"raw\"},\"soil\":{\"E2\":11031611.669069378,\"E2_over_E1\":1.0,\"E2_over_eta1\":0.7,\"damping\":0.0,"
    "\"density\":1218.0,\"initial_stress\":\"geostatic\",\"model\":\"sls\",\"poisson\":0.185,\"shear_modulus\":2068427."
    "1879505082,\"unloading_ratio\":1.0},\"solver\":{\"beta\":0.0,\"end_time\":0.05,\"gamma\":0.5,\"gravity\":9.81,\"h"
    "ourglass\":\"flanagan-belytschko\",\"hourglass_strength\":0.1,\"integrator\":\"central-difference\",\"kinemati"
    "cs\":\"updated-lagrangian\",\"max_steps\":10000000,\"mesh_motion\":\"lagrangian\",\"residual_force\":true,\"safe"
    "ty\":0.5},\"wheel\":{\"angle\":0.2426007660272118,\"enabled\":false,\"inertia\":0.774031883320234,\"load\":[0.0"
    ",41368.461021922645],\"mass\":4.535923700000001,\"motion\":\"free\",\"omega\":0.0,\"radius\":0.584199999999999"
    "9,\"slip\":0.0,\"speed\":42.4688,\"torque\":0.0,\"touchdown_x\":0.9144000000000001,\"width\":0.4064}},\"program"
    "\":{\"name\":\"wheelsoil\",\"version\":\"0.2.0\"},\"results\":{\"end_reason\":\"end time reached\",\"end_time\":0.050"
    "15521180002211,\"energy_balance_error\":1.87763527214255e-16,\"final\":{\"drag_ratio\":null,\"omega\":null,\""
    "sinkage_ratio\":null,\"time\":0.05015521180002211,\"vx_w\":null,\"vy_w\":null,\"x_w\":null,\"y_w\":null},\"hourg"
    "lass_energy_ratio\":0.0019669079177745226,\"hourglass_stored_fraction\":1.0352746445117706,\"hourglass_s"
    "tored_ratio\":0.002039183112574156,\"hourglass_work_ratio\":0.001259195610099123,\"initial_kinetic_energ"
    "y\":0.0,\"max_aspect_ratio\":1.0076919321031252,\"max_corner_angle\":90.50168101860534,\"max_stored_elasti"
    "c_energy\":93.47079469839132,\"max_strain_energy\":96.90543433446868,\"min_corner_angle\":89.539046796478"
    "98,\"min_scaled_jacobian\":0.9999616666032647,\"steps\":100},\"run\":{\"directory\":\"RUN_DIRECTORY\",\"element"
    "_updates_per_second\":8477184.082900079,\"mesh_quality\":\"good\",\"status\":\"completed\",\"threads\":2,\"wall_"
    "seconds\":0.014155644,\"warnings\":[]},\"title\":\"Wave propagation from a strip load on soil A\"}")
# The keys the program adds to a null rut (src/output/surface_rut.cpp), and a null the report
# does not know.
PLASTIC_SUMMARY["results"].update({
    "rut_kind": "rut", "future_measure": None,
    "rut_depth_missing": "no stretch behind the wheel: the rear of its contact patch is 0.252 m past the touch-down "
                         "point, less than the two contact lengths (2 x 0.292 m) left out where it came down and "
                         "where it still presses"})

# The history columns of each kind of run (docs/model.md 12).
GEAR_COLUMNS = (
    "time,x_w,y_w,vx_w,vy_w,omega,alpha,y_sprung,vy_sprung,strut_stroke,strut_velocity,strut_force,drag,"
    "drag_total,drag_ratio,vertical_force,hourglass_load_share,sinkage,sinkage_ratio,edge_penetration,thrust,"
    "rolling_resistance,torque,torque_total,drawbar_pull,slip,contact_first,contact_last,angle_first,angle_last,n_contact,n_stick,"
    "n_slip,ke_soil,ke_wheel,ke_sprung,strain_energy,energy_base,stored_elastic_energy,energy_strut_air,"
    "energy_strut_stop,work_external,energy_boundary,energy_damping,energy_orifice,energy_friction,"
    "energy_impact,energy_hourglass,hourglass_spring_energy,hourglass_dissipated_energy").split(",")
PLASTIC_COLUMNS = (
    "time,x_w,y_w,vx_w,vy_w,omega,alpha,drag,drag_total,drag_ratio,vertical_force,hourglass_load_share,sinkage,"
    "sinkage_ratio,edge_penetration,thrust,rolling_resistance,torque,torque_total,drawbar_pull,slip,contact_first,contact_last,"
    "angle_first,angle_last,n_contact,n_stick,n_slip,ke_soil,ke_wheel,strain_energy,energy_base,"
    "stored_elastic_energy,work_external,energy_boundary,energy_damping,energy_plastic,energy_friction,"
    "energy_impact,energy_hourglass").split(",")
SOIL_COLUMNS = ("time,ke_soil,strain_energy,stored_elastic_energy,work_external,energy_boundary,energy_damping,"
                "energy_hourglass,hourglass_spring_energy,hourglass_dissipated_energy").split(",")

# Smooth made-up values of the columns a figure reads as such; any other column gets a positive wave.
SHAPES = {
    "x_w": lambda t: 0.9144 + 40.0 * t, "y_w": lambda t: -0.5842 + 0.5 * t, "vx_w": lambda t: 42.0 - 10.0 * t,
    "vy_w": lambda t: 3.0 - 40.0 * t, "drag_ratio": lambda t: 0.3 + 0.2 * math.sin(80.0 * t),
    "sinkage_ratio": lambda t: 2.0 * t, "contact_first": lambda t: 11.0, "contact_last": lambda t: 13.0,
    "angle_first": lambda t: 95.0, "angle_last": lambda t: 80.0, "n_contact": lambda t: 3.0,
    "n_stick": lambda t: 1.0, "n_slip": lambda t: 2.0, "strut_stroke": lambda t: t,
    "strut_force": lambda t: 1.0e5 * (1.0 + math.sin(30.0 * t)), "vertical_force": lambda t: 4.0e5,
}


def write_history(path, columns, end_time, rows=41):
    """A history.csv of made-up rows; a wheel's column of a run with several ("rear.x_w") gets the
    shape of its part (x_w), the rear wheel 1.5 m behind."""
    def shape(n, c):
        wheel, _, part = c.rpartition(".")
        f = SHAPES.get(part, lambda t: (n + 1) * (1.0 + math.sin(50.0 * t + n)))
        return (lambda t: f(t) - 1.5) if (wheel, part) == ("rear", "x_w") else f
    shapes = [shape(n, c) for n, c in enumerate(columns[1:])]
    lines = [",".join(columns)]
    for k in range(rows):
        t = end_time * k / (rows - 1)
        values = [t] + [f(t) for f in shapes]
        lines.append(",".join(f"{v:.9g}" for v in values))
    path.write_text("\n".join(lines) + "\n")


# A run with two wheels (docs/model.md 12, several [[wheels]]): "front" on its landing gear, "rear"
# towed; made from the gear run. Per-wheel history columns are prefixed with the wheel's name,
# summary.json has inputs.wheels and results.wheels, contacts.csv a body column.
WHEEL_PARTS = (
    "x_w,y_w,vx_w,vy_w,omega,alpha,drag,drag_total,drag_ratio,vertical_force,hourglass_load_share,sinkage,"
    "sinkage_ratio,edge_penetration,thrust,rolling_resistance,torque,torque_total,drawbar_pull,slip,contact_first,"
    "contact_last,angle_first,angle_last,n_contact,n_stick,n_slip,ke_wheel,energy_friction,energy_impact").split(",")
GEAR_PARTS = ("y_sprung,vy_sprung,ke_sprung,strut_stroke,strut_velocity,strut_force,energy_strut_air,"
              "energy_strut_stop,energy_orifice").split(",")
GLOBAL_RESULTS = ("steps", "end_time", "end_reason", "energy_balance_error", "initial_kinetic_energy",
                  "hourglass_energy_ratio", "hourglass_work_ratio", "hourglass_stored_ratio",
                  "hourglass_stored_fraction", "max_strain_energy", "max_stored_elastic_energy", "min_corner_angle",
                  "max_corner_angle", "max_aspect_ratio", "min_scaled_jacobian")
TWO_WHEEL_COLUMNS = (["time"] + [f"front.{c}" for c in WHEEL_PARTS + GEAR_PARTS] + [f"rear.{c}" for c in WHEEL_PARTS]
                     + [c for c in GEAR_COLUMNS[1:] if c not in WHEEL_PARTS + GEAR_PARTS])


def two_wheel_summary(one):
    """The gear run's summary.json as a run with a front wheel on the gear and a towed rear wheel."""
    s = copy.deepcopy(one)
    inputs, results = s["inputs"], s["results"]
    wheel, gear = inputs.pop("wheel"), inputs.pop("gear")
    del wheel["enabled"]
    rear = dict(wheel, name="rear", motion="towed", touchdown_x=wheel["touchdown_x"] - 1.5)
    inputs["wheels"] = [dict(wheel, name="front", gear=gear), rear]
    per_wheel = {k: v for k, v in results.items() if k not in GLOBAL_RESULTS and k != "final"}
    final = {k: v for k, v in results["final"].items() if k != "time"}
    front = dict(per_wheel, final=final)
    rear_results = {k: v for k, v in per_wheel.items() if "strut" not in k and "stroke" not in k
                    and "load_factor" not in k}
    rear_results.update(mean_drag_ratio=0.4123, rut_depth=None, rut_depth_missing="the rear wheel ran in the front "
                        "wheel's rut", final=dict(final, x_w=final["x_w"] - 1.5))
    s["results"] = {k: v for k, v in results.items() if k in GLOBAL_RESULTS}
    s["results"].update(final={"time": results["final"]["time"]}, wheels={"front": front, "rear": rear_results})
    return s


def write_two_wheel_contacts(directory, t):
    """contacts.csv of both wheels at time t, with the body column: front 2 stick + 1 slip, rear 1 + 1."""
    header = "time,node,x,y,angle,normal_force,tangential_force,normal_ratio,tangential_ratio,state,edge,body"
    rows = [(0, 3.30, 95.0, "stick", "front"), (1, 3.34, 90.0, "stick", "front"), (2, 3.38, 85.0, "slip", "front"),
            (0, 1.80, 92.0, "stick", "rear"), (1, 1.84, 88.0, "slip", "rear")]
    lines = [header] + [f"{t!r},{node},{x},0.05,{angle},1000,-300,0.1,-0.03,{state},0,{body}"
                        for node, x, angle, state, body in rows]
    (directory / "contacts.csv").write_text("\n".join(lines) + "\n")


def vtu_text(t):
    """A 3 x 3 node grid (2 x 2 quads, y down) as an ASCII VTU, moving with t."""
    points = [(x, y, 0.0) for y in (0.0, 0.5, 1.0) for x in (0.0, 1.0, 2.0)]
    disp = [(0.0, 0.01 * t * (1.0 - y), 0.0) for _, y, _ in points]
    vel = [(0.1 * t, 0.2 * t * (1.0 - y), 0.0) for _, y, _ in points]
    quads = [(0, 1, 4, 3), (1, 2, 5, 4), (3, 4, 7, 6), (4, 5, 8, 7)]

    def array(name, values, ncomp, kind="Float64"):
        flat = " ".join(f"{v:g}" for item in values for v in (item if isinstance(item, tuple) else (item,)))
        return f'<DataArray type="{kind}" Name="{name}" NumberOfComponents="{ncomp}" format="ascii">{flat}</DataArray>'
    return ('<?xml version="1.0"?><VTKFile type="UnstructuredGrid" version="1.0"><UnstructuredGrid>'
            f'<Piece NumberOfPoints="9" NumberOfCells="4"><Points>{array("Points", points, 3)}</Points><Cells>'
            + array("connectivity", [i for q in quads for i in q], 1, "Int32")
            + array("offsets", [4, 8, 12, 16], 1, "Int32") + array("types", [9] * 4, 1, "UInt8")
            + "</Cells><PointData>" + array("initial_position", points, 3) + array("displacement", disp, 3)
            + array("velocity", vel, 3) + "</PointData></Piece></UnstructuredGrid></VTKFile>\n")


def write_fields(directory, times):
    (directory / "fields").mkdir()
    sets = []
    for k, t in enumerate(times):
        (directory / "fields" / f"field_{k:04d}.vtu").write_text(vtu_text(t))
        sets.append(f'<DataSet timestep="{t!r}" group="" part="0" file="fields/field_{k:04d}.vtu"/>')
    (directory / "fields.pvd").write_text('<?xml version="1.0"?><VTKFile type="Collection" version="0.1">'
                                          "<Collection>" + "".join(sets) + "</Collection></VTKFile>\n")


def make_run(base, name, summary, columns, snapshots=()):
    directory = base / name
    directory.mkdir()
    summary = copy.deepcopy(summary)
    summary["run"]["directory"] = str(directory)
    (directory / "summary.json").write_text(json.dumps(summary, indent=2))
    write_history(directory / "history.csv", columns, summary["results"]["end_time"])
    if snapshots:
        write_fields(directory, snapshots)
    return directory


def plot(directory, *options):
    """Runs plot_run.py on directory: (exit status, stderr, report.html with its entities decoded)."""
    r = subprocess.run([sys.executable, str(PLOT_RUN), str(directory), *options], capture_output=True, text=True,
                       timeout=120)
    report = (directory / "report.html").read_text() if (directory / "report.html").is_file() else ""
    report = html.unescape(report)  # "scenario's", not "scenario&#x27;s"
    return r.returncode, r.stderr, report


FAILURES = []


def check(condition, fact):
    if not condition:
        FAILURES.append(fact)
        print(f"FAIL: {fact}", file=sys.stderr)


def key_rows(report):
    """{label: (value, unit)} of the table "What to read first"."""
    m = re.search(r'<table class="key">(.*?)</table>', report, re.S)
    rows = re.findall(r"<tr><th>(.*?)</th><td[^>]*>(.*?)</td><td>(.*?)</td>", m.group(1)) if m else []
    return {label: (value, unit) for label, value, unit in rows}


def check_every_report(name, report):
    # A null says why: the word None (Python's null) never shows.
    check(re.search(r"\bNone\b", report) is None, f"{name}: no 'None' in the report")
    # Every number has a known unit: "?" is what the report writer shows for a key UNITS lacks.
    check("<td>?</td>" not in report, f"{name}: no unit '?' in the report")
    # 4 significant digits: no number of a table shows more (the JSON double has 17); integers are exact.
    long = [n for cell in re.findall(r"<td>([^<]*)</td>", report)
            for n in re.findall(r"\d+\.\d+(?:e[+-]\d+)?|\d+e[+-]\d+", cell)
            if len(re.sub(r"e.*|\.", "", n).lstrip("0")) > 4]
    check(not long, f"{name}: table numbers with at most 4 significant digits (got {long[:5]})")
    # Every figure caption is a sentence: a capital letter first, a full stop last.
    for caption in re.findall(r"<figcaption>(.*?)</figcaption>", report, re.S):
        check(caption[:1].isupper() and caption.rstrip().endswith("."), f"{name}: caption is a sentence: {caption[:60]}")


def order_of(report, *marks):
    """Positions of marks in the report (-1 for one not found)."""
    return [report.find(m) for m in marks]


def check_gear(directory, status, stderr, report):
    check(status == 0, f"gear: exit status 0 (got {status}; {stderr[-500:]})")
    check_every_report("gear", report)
    check("free wheel lost" not in report, "gear: a tire on its gear is held at speed: no free-wheel note")
    # The key table comes after the intro paragraph and before the full tables.
    intro, key, summary = order_of(report, "<p>This is the report", "<h2>What to read first</h2>", "<h2>Summary</h2>")
    check(0 <= intro < key < summary, "gear: intro, then What to read first, then Summary")
    rows = key_rows(report)
    # The key results, scaled to the units an engineer reads, with 4 significant figures.
    expected = {"Mean drag ratio D/W": ("0.4763", "-"), "Peak drag ratio D/W, filtered (5 ms mean)": ("0.7189", "-"),
                "Peak sinkage": ("142.9", "mm"), "Peak sinkage ratio (sinkage / radius)": ("0.2446", "-"),
                "Residual depression depth (elastic or viscoelastic soil: recovers with time)": ("8.589", "mm"),
                "Peak strut force, filtered (5 ms mean)": ("182.0", "kN"),
                "Peak strut force, single row": ("247.4", "kN"), "Peak load factor, filtered (5 ms mean)": ("1.393", "-"),
                "Peak strut stroke": ("164.4", "mm"), "Spin-up time": ("62.94", "ms")}
    for label, cell in expected.items():
        check(rows.get(label) == cell, f"gear: key row {label!r} is {cell} (got {rows.get(label)})")
    # The mean drag's window is named with it.
    check("time mean from t = 0.01 s (10 ms after the first contact) to 0.1201 s" in report, "gear: mean drag window")
    # The raw key names stay in the full tables (tests/app/test_figures.cpp reads them).
    check("<th>peak_drag_ratio</th>" in report and "<th>peak_strut_force</th>" in report, "gear: raw keys shown")
    # A float in the SI tables: 4 significant digits (E2 = 11031611.67 Pa); an integer stays exact.
    check("<th>soil.E2</th><td>1.103e+07</td><td>Pa</td>" in report, "gear: soil.E2 as 1.103e+07 Pa")
    check("<th>steps</th><td>555</td><td>count</td>" in report, "gear: steps as the integer 555")
    check("<th>soil.damping</th><td>0</td><td>1/s</td>" in report, "gear: soil.damping in 1/s (model.md 2)")
    # The intro names the directory written (run.directory); output.directory says it is the scenario's.
    check(f"the run written to <code>{directory}</code>" in report, "gear: intro names run.directory")
    check(f"<th>output.directory (scenario's default; this run wrote {directory})</th>" in report,
          "gear: output.directory labelled as the scenario's default")
    # The figure time, in a plain sentence: the snapshot after t = 0 nearest the middle of the run.
    check("The contact-force and field figures show the snapshot at t = 0.0601 s, the one after t = 0 nearest "
          "the middle of the run (t = 0.06007 s)." in report, "gear: the figure time sentence")
    # Progress: one line per figure, in order, "drawing NAME (k of N)", flushed before each figure.
    progress = re.findall(r"^plot_run\.py: drawing (\S+) \((\d+) of (\d+)\)$", stderr, re.M)
    check(len(progress) > 10 and progress[0][0] == "drag_ratio.png"
          and all(int(k) == i + 1 and int(n) == len(progress) for i, (_, k, n) in enumerate(progress)),
          f"gear: progress lines 1 .. N without --quiet (got {len(progress)})")


def check_plastic(status, stderr, report):
    check(status == 0, f"plastic: exit status 0 (got {status}; {stderr[-500:]})")
    check_every_report("plastic", report)
    # The key table comes before the warnings.
    key, warn = order_of(report, "<h2>What to read first</h2>", "<h2>Warnings</h2>")
    check(0 <= key < warn, "plastic: What to read first before Warnings")
    rows = key_rows(report)
    # A null rut_depth shows results.rut_depth_missing, in the key table and in the results table.
    missing = PLASTIC_SUMMARY["results"]["rut_depth_missing"]
    check(rows.get("Rut depth (permanent: the soil yields)", ("",))[0] == missing, "plastic: rut row shows the reason")
    check(f'<th>rut_depth</th><td class="why">{missing}</td>' in report, "plastic: rut_depth's reason in Results")
    # Other nulls say why (docs/model.md 10.1), and an unknown one that it was not computed.
    check('<th>touchdown_duration</th><td class="why">the wheel still descends at the end of the run</td>' in report,
          "plastic: touchdown_duration's reason")
    check('<th>future_measure</th><td class="why">not computed in this run</td>' in report,
          "plastic: an unknown null is 'not computed in this run'")
    # No gear: no strut rows.
    check(not any("strut" in label for label in rows), "plastic: no strut rows without a gear")
    # The free 10 lb wheel kept 5 of its 41 m/s: the report says why (nothing holds it at speed).
    check("The free wheel lost 88 % of its forward speed (41.23 to 4.994 m/s)" in report,
          "plastic: the free wheel's loss of speed is explained")
    # --quiet: no progress lines.
    check("drawing" not in stderr, "plastic: no progress lines with --quiet")


def check_wave(status, stderr, report):
    check(status == 0, f"wave: exit status 0 (got {status}; {stderr[-500:]})")
    check_every_report("wave", report)
    # A soil-only run gets a one-line note instead of the key table.
    check("<h2>What to read first</h2>" not in report and "soil-only run (no wheel)" in report,
          "wave: soil-only note, no key table")
    check("no wheel in this run" not in report, "wave: the wheel's null final state is left out")


def check_late_time(status, stderr, report):
    check(status == 0, f"late: exit status 0 (got {status}; {stderr[-500:]})")
    check_every_report("late", report)
    # --time beyond the end: a warning on stderr (with --quiet too) naming the time asked for, the
    # run's end and the snapshot shown, and the same in the report's intro.
    warning = ("--time 5 s is after the run's end (0.1201 s); the figures show the last snapshot, t = 0.1201 s")
    check(f"plot_run.py: warning: {warning}" in stderr, f"late: warning on stderr (got {stderr[-300:]!r})")
    check(f"Warning: {warning}." in report, "late: the same warning in the report's intro")
    check("Deformed grid at t = 0.1201 s (snapshot field_0002.vtu" in report, "late: the grid shows the last snapshot")
    # A null spin-up time says the wheel did not spin up; without rut_kind the rut row keeps a plain label.
    rows = key_rows(report)
    check(rows.get("Spin-up time", ("",))[0].startswith("the wheel did not spin up in the run"),
          f"late: null spin-up time explained (got {rows.get('Spin-up time')})")
    check("Rut depth (settlement behind the wheel)" in rows, "late: rut label without results.rut_kind")
    check("drawing" not in stderr, "late: no progress lines with --quiet")


def check_two_wheels(status, stderr, report):
    check(status == 0, f"two wheels: exit status 0 (got {status}; {stderr[-800:]})")
    check_every_report("two wheels", report)
    check("): failed, " not in report, "two wheels: no figure failed")
    # "What to read first": one table per wheel, named, with the keys under results.wheels.NAME.
    for name in ("front", "rear"):
        check(f"<caption>Key results of wheel {name} (model.md 10.1), 4 significant figures</caption>" in report,
              f"two wheels: key table of {name}")
        check(f"<code>results.wheels.{name}.mean_drag_ratio</code>" in report, f"two wheels: key path of {name}")
        check(f"<caption>Results of wheel {name}</caption>" in report, f"two wheels: results table of {name}")
        check(f"<caption>Key inputs of wheel {name} (SI)</caption>" in report, f"two wheels: inputs table of {name}")
    check("<td>0.4123</td><td>-</td>" in report, "two wheels: the rear wheel's own mean drag ratio")
    check('<td class="why">the rear wheel ran in the front wheel\'s rut</td>' in report,
          "two wheels: the rear wheel's rut_depth_missing")
    check("<caption>Results</caption>" in report and "<th>wheels." not in report,
          "two wheels: the global results table without the wheels' keys")
    check("soil-only" not in report, "two wheels: not taken for a soil-only run")
    # The figures name the wheels.
    check("for front, " in report and " for rear." in report, "two wheels: the captions name both wheels")
    check("front: 2 nodes stick and 1 slip; rear: 1 nodes stick and 1 slip." in report,
          "two wheels: contact forces of each wheel (contacts.csv body)")
    check("are summed into one line" in report, "two wheels: the energy figure sums the wheels' columns")
    check("front, a peak stroke of" in report and "rear, a peak stroke" not in report,
          "two wheels: the strut of the wheel on the gear only")
    check(re.search(r"Deformed grid at t = [0-9.e+-]+ s \(snapshot field_0001.vtu", report) is not None,
          "two wheels: the deformed-grid caption keeps its form")


def main():
    gear = copy.deepcopy(GEAR_SUMMARY)
    gear["results"]["rut_kind"] = "residual depression"  # the keys the program adds (surface_rut.hpp)
    plastic = copy.deepcopy(PLASTIC_SUMMARY)
    late = copy.deepcopy(GEAR_SUMMARY)
    late["results"]["spin_up_time"] = None
    snapshots = (0.0, 0.06010324933, 0.1201482756)
    with tempfile.TemporaryDirectory(prefix="wheelsoil_test_report_") as tmp:
        base = pathlib.Path(tmp)
        jobs = [(make_run(base, "gear", gear, GEAR_COLUMNS, snapshots), ()),
                (make_run(base, "plastic", plastic, PLASTIC_COLUMNS), ("--quiet",)),
                (make_run(base, "wave", WAVE_SUMMARY, SOIL_COLUMNS), ("-q",)),
                (make_run(base, "late", late, GEAR_COLUMNS, snapshots), ("--time", "5", "--quiet")),
                (make_run(base, "two", two_wheel_summary(gear), TWO_WHEEL_COLUMNS, snapshots), ("-q",))]
        write_two_wheel_contacts(jobs[4][0], snapshots[1])
        with ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda job: plot(job[0], *job[1]), jobs))
        check_gear(jobs[0][0], *results[0])
        check_plastic(*results[1])
        check_wave(*results[2])
        check_late_time(*results[3])
        check_two_wheels(*results[4])
    print(f"test_report: {len(FAILURES)} failure(s)" if FAILURES else "test_report: all checks hold")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
