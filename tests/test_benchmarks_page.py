"""The benchmarks page's flow-speed block (studies/benchmarks.py) from a measurement with known numbers."""
from store import results
from studies import benchmarks


def bed(n, loaded_1, remade_1, loaded_2, remade_2):
    med = {"1": dict(loaded=loaded_1, remade=remade_1), "2": dict(loaded=loaded_2, remade=remade_2)}
    return dict(bed=f"/beds/{n}", n_bodies=n, median_ms=med, machine=dict(cpu="a CPU"),
                remade_over_loaded={t: med[t]["remade"] / med[t]["loaded"] for t in med},
                two_threads_gain={w: med["1"][w] / med["2"][w] for w in ("loaded", "remade")})


def test_the_targets_are_judged_at_the_largest_bed_and_a_runs_hours_follow_from_its_steps(tmp_path):
    results.write_json(str(tmp_path / "bench" / "flow_speed.json"),
                       dict(steps=200, rounds=2, git_commit="0" * 40,
                            beds=[bed(6380, 10.0, 5.0, 8.0, 2.0), bed(25522, 100.0, 60.0, 80.0, 40.0)]))
    text = benchmarks.flow_speed(str(tmp_path))
    assert "remade over loaded on one thread 0.60 (target at most 0.65: met)" in text
    assert "the second thread x1.50 (target at least x1.4: met)" in text
    assert "25522 bodies 2.5 h on one thread, 1.7 h on two" in text      # 150 000 steps x 60 ms; x 40 ms


def test_the_largest_beds_plan_scales_a_cpus_step_by_the_ratio_another_cpu_measured(tmp_path):
    """CPU B measured only the small bed, at half CPU A's step; A measured both, the large one 4 times the small:
    B's large step is 2 times its small one's; the bed's build scales by the CPUs' builds of the same beds."""
    large = benchmarks.bodies_of(dict(n_spheres=30000, floor_spheres=1601))
    small_and_large = [bed(8300, 10.0, 10.0, 8.0, 6.0), bed(large, 40.0, 40.0, 32.0, 24.0)]
    for name, cpu, beds in (("flow_speed", "CPU A", small_and_large),
                            ("flow_speed_b", "CPU B", [bed(8300, 5.0, 5.0, 4.0, 3.0)])):
        for b in beds:
            b["machine"] = dict(cpu=cpu)
        results.write_json(str(tmp_path / "bench" / f"{name}.json"), dict(steps=100, rounds=1, beds=beds))
    results.write_json(str(tmp_path / benchmarks.LARGEST_BED), dict(n_spheres=30000, floor_spheres=1601,
                                                                   wall_time_s=6000.0, machine=dict(cpu="CPU A")))
    for seed, cpu, seconds in ((1, "CPU A", 1200.0), (2, "CPU B", 600.0)):
        results.write_json(str(tmp_path / benchmarks.BUILD_RATIO_BEDS / "beds" / f"s{seed}" / "bed.json"),
                           dict(wall_time_s=seconds, threads=1, machine=dict(cpu=cpu)))
    text = benchmarks.largest_plan(str(tmp_path))
    assert text.startswith("On CPU B: a flow step of the 33202 bodies, contacts remade, about 20 ms on one thread and "
                           "12 ms on two") and "x4.00 and x4.00" in text
    assert "about 50 min (its 100 min on the CPU A times 0.50" in text
    assert "cell80_case5_P3.6_seed1, 30 t+: 0.8 h on one thread, 0.5 h on two" in text   # 150 000 steps x 20 ms; x 12
    assert "CPU A:" not in text
    b_large = dict(bed(large, 20.0, 20.0, 16.0, 12.0), machine=dict(cpu="CPU B"))      # B measures the large bed too
    results.write_json(str(tmp_path / "bench" / "flow_speed_b.json"), dict(steps=100, rounds=1, beds=[b_large]))
    assert benchmarks.largest_plan(str(tmp_path)) == "Every CPU measured has measured the 80 x 48 d bed."


def test_a_rebuilt_bed_is_compared_field_by_field_but_for_its_machine_commit_and_wall_time(tmp_path):
    first = dict(machine=dict(cpu="CPU A"), git_commit="a" * 40, wall_time_s=10.0, threads=1, surface_m=dict(max=0.1),
                 settle=dict(history=dict(mean=[1.0, 0.5])))
    results.write_json(str(tmp_path / "set" / "beds" / "bed1" / "bed.json"), first)
    results.write_json(str(tmp_path / "set" / "beds" / "bed2" / "bed.json"), first)
    again = dict(first, machine=dict(cpu="CPU B"), git_commit="b" * 40, wall_time_s=7.0)
    results.write_json(str(tmp_path / "bench" / "rebuilds" / "set" / "bed1" / "bed.json"), again)
    results.write_json(str(tmp_path / "bench" / "rebuilds" / "set" / "bed2" / "bed.json"),
                       dict(again, settle=dict(history=dict(mean=[1.0, 0.5000000000000001]))))
    text = benchmarks.rebuilds(str(tmp_path))
    assert "| set/bed1 | CPU A (aaaaaaa) | CPU B (bbbbbbb) | 1, 1 | 3 | none: the same bits |" in text
    assert "| set/bed2 | CPU A (aaaaaaa) | CPU B (bbbbbbb) | 1, 1 | 3 | settle |" in text
