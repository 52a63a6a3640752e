"""RocketPy's side of the Monte Carlo benchmark (runs in the bench venv, `requirements/bench.txt`).

Reads the vehicle that bench_monte_carlo.py exported from the twin's own models (the same
.eng file and propellant mass, the twin's dry mass, CG and inertia, its zero-incidence
axial-force curves as drag, the same fins, nose, boattail, rail and parachutes) and times:
one Flight to touchdown (median of 3 after one warm-up), a plain loop of N Flights with the
paper's Table 6 drawn by numpy, and RocketPy's own MonteCarlo class on N flights.

    python bench/rocketpy_side.py SPEC.json OUT.json N_LOOP N_MONTECARLO
"""
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from rocketpy import (Environment, Flight, MonteCarlo, Rocket, SolidMotor, StochasticEnvironment, StochasticFlight,
                      StochasticNoseCone, StochasticParachute, StochasticRocket, StochasticSolidMotor, StochasticTail,
                      StochasticTrapezoidalFins)


def build(spec, drag=1.0, thrust=1.0, cg=1.0, chute=1.0):
    m = spec["motor"]
    curve = np.array(m["thrust_curve"]) * [1.0, thrust]
    motor = SolidMotor(
        thrust_source=curve.tolist(), dry_mass=m["dry_mass_kg"], dry_inertia=m["dry_inertia"],
        nozzle_radius=m["nozzle_radius_m"], grain_number=1, grain_density=m["grain_density_kgpm3"],
        grain_outer_radius=m["grain_outer_radius_m"], grain_initial_inner_radius=m["grain_inner_radius_m"],
        grain_initial_height=m["grain_length_m"], grain_separation=0.0,
        grains_center_of_mass_position=m["grain_cg_from_nozzle_m"],
        center_of_dry_mass_position=m["dry_cg_from_nozzle_m"], nozzle_position=0.0,
        coordinate_system_orientation="nozzle_to_combustion_chamber")
    r = spec["rocket"]
    off = [[mach, cd * drag] for mach, cd in r["power_off_drag"]]
    on = [[mach, cd * drag] for mach, cd in r["power_on_drag"]]
    rocket = Rocket(radius=r["radius_m"], mass=r["mass_kg"], inertia=r["inertia"], power_off_drag=off,
                    power_on_drag=on, center_of_mass_without_motor=r["cg_from_nose_m"] * cg,
                    coordinate_system_orientation="nose_to_tail")
    rocket.add_motor(motor, position=r["nozzle_from_nose_m"])
    nose = rocket.add_nose(length=r["nose_length_m"], kind="von karman", position=0.0)
    f = r["fins"]
    fins = rocket.add_trapezoidal_fins(n=f["count"], root_chord=f["root_chord_m"], tip_chord=f["tip_chord_m"],
                                       span=f["span_m"], position=f["position_m"], sweep_length=f["sweep_length_m"])
    tail = rocket.add_tail(top_radius=r["radius_m"], bottom_radius=r["tail_bottom_radius_m"],
                           length=r["tail_length_m"], position=r["tail_position_m"])
    rocket.set_rail_buttons(upper_button_position=r["rail_buttons_m"][0], lower_button_position=r["rail_buttons_m"][1])
    chutes = []
    for c in spec["parachutes"]:
        trig = "apogee" if c["trigger"] == "apogee" else float(c["altitude_m"])
        chutes.append(rocket.add_parachute(c["name"], cd_s=c["cd_s_m2"] * chute, trigger=trig, sampling_rate=100,
                                           lag=c["lag_s"]))
    env = Environment(latitude=spec["site"]["latitude_deg"], longitude=spec["site"]["longitude_deg"],
                      elevation=spec["site"]["altitude_m"])
    env.set_atmospheric_model(type="standard_atmosphere")
    return rocket, env, motor, nose, fins, tail, chutes


def fly(spec, inclination=None, heading=None, **factors):
    rocket, env, *_ = build(spec, **factors)
    s = spec["site"]
    return Flight(rocket=rocket, environment=env, rail_length=s["rail_length_m"],
                  inclination=inclination if inclination is not None else s["elevation_deg"],
                  heading=heading if heading is not None else s["azimuth_deg"], max_time=spec["max_time_s"])


def main():
    spec = json.loads(Path(sys.argv[1]).read_text())
    out_path, n_loop, n_mc = Path(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    res = {}
    t0 = time.perf_counter()
    f = fly(spec)
    res["first_flight_s"] = time.perf_counter() - t0
    res["nominal"] = {"apogee_m": float(f.apogee - spec["site"]["altitude_m"]), "max_speed_mps": float(f.max_speed),
                      "touchdown_time_s": float(f.t_final)}
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        fly(spec)
        times.append(time.perf_counter() - t0)
    res["one_flight_s"] = statistics.median(times)
    res["one_flight_runs_s"] = times
    rng = np.random.default_rng(1)
    t0 = time.perf_counter()
    apo = []
    for _ in range(n_loop):
        f = fly(spec, inclination=spec["site"]["elevation_deg"] + rng.normal(0, 1),
                heading=spec["site"]["azimuth_deg"] + rng.normal(0, 1), drag=rng.normal(1, 0.004),
                thrust=rng.normal(1, 0.0011), cg=rng.normal(1, 0.00612), chute=rng.normal(1, 0.1))
        apo.append(f.apogee - spec["site"]["altitude_m"])
    dt = time.perf_counter() - t0
    res["plain_loop"] = {"flights": n_loop, "wall_s": dt, "flights_per_s": n_loop / dt,
                         "apogee_mean_m": float(np.mean(apo)), "apogee_std_m": float(np.std(apo, ddof=1))}
    if n_mc > 0:
        rocket, env, motor, nose, fins, tail, chutes = build(spec)
        s = spec["site"]
        flight = Flight(rocket=rocket, environment=env, rail_length=s["rail_length_m"], inclination=s["elevation_deg"],
                        heading=s["azimuth_deg"], max_time=spec["max_time_s"])
        # stochastic classes read a bare number as a standard deviation: positions are passed as (value, 0)
        r = spec["rocket"]
        smotor = StochasticSolidMotor(solid_motor=motor, total_impulse=(motor.total_impulse,
                                                                         0.0011 * motor.total_impulse))
        srocket = StochasticRocket(rocket=rocket, power_off_drag_factor=(1, 0.004), power_on_drag_factor=(1, 0.004),
                                   center_of_mass_without_motor=(r["cg_from_nose_m"], 0.00612 * r["cg_from_nose_m"]))
        srocket.add_motor(smotor, position=(r["nozzle_from_nose_m"], 0))
        srocket.add_nose(StochasticNoseCone(nose), position=(0.0, 0))
        srocket.add_trapezoidal_fins(StochasticTrapezoidalFins(fins), position=(r["fins"]["position_m"], 0))
        srocket.add_tail(StochasticTail(tail), position=(r["tail_position_m"], 0))
        for c in chutes:
            srocket.add_parachute(StochasticParachute(c, cd_s=(c.cd_s, 0.1 * c.cd_s)))
        sflight = StochasticFlight(flight, inclination=(s["elevation_deg"], 1.0), heading=(s["azimuth_deg"], 1.0))
        senv = StochasticEnvironment(env)
        with tempfile.TemporaryDirectory() as tmp:
            mc = MonteCarlo(str(Path(tmp) / "mc"), senv, srocket, sflight)
            t0 = time.perf_counter()
            mc.simulate(number_of_simulations=n_mc, append=False)
            dt = time.perf_counter() - t0
        res["montecarlo_class"] = {"flights": n_mc, "wall_s": dt, "flights_per_s": n_mc / dt}
    out_path.write_text(json.dumps(res, indent=2))
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
