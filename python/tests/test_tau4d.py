"""Tests of the Python module: the closed form against the CLI, the environment against
`plan --planner itaug`, errors, the checker, training, and the examples.

    PYTHONPATH=build/python TAU4D_BIN=build/tau4d python3 -m unittest discover -s python/tests
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import tau4d

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("TAU4D_BIN", str(ROOT / "build" / "tau4d"))


def lone_uav_scenario(rng):
    start = rng.uniform(3, 22, size=3)
    goal = rng.uniform(3, 22, size=3)
    return {
        "format": "tau4d.scenario/1", "name": "lone",
        "space": {"min": [0, 0, 0], "max": [25, 25, 25]},
        "r_safe": 1.0, "r_avoid": 3.0, "r_comm": 10.0, "v_max": 50.0,
        "uavs": [{"id": "u", "start": {"time": 0.0, "position": list(start),
                                       "velocity": list(rng.uniform(-0.3, 0.3, size=3))},
                  "waypoints": [{"time": float(rng.uniform(8, 30)), "position": list(goal),
                                 "velocity": list(rng.uniform(-0.3, 0.3, size=3))}]}],
    }


class ModuleTest(unittest.TestCase):
    def test_version_and_help(self):
        self.assertRegex(tau4d.__version__, r"^\d+\.\d+\.\d+$")
        for name in tau4d.__all__:
            if callable(getattr(tau4d, name)):
                self.assertTrue(getattr(tau4d, name).__doc__, name)

    def test_closed_form_matches_the_cli_on_random_cases(self):
        rng = np.random.default_rng(7)
        with tempfile.TemporaryDirectory() as tmp:
            for case in range(8):
                sc = lone_uav_scenario(rng)
                k = rng.uniform(0.05, 0.45, size=3)
                path = pathlib.Path(tmp) / f"s{case}.json"
                path.write_text(json.dumps(sc))
                out = pathlib.Path(tmp) / f"p{case}.json"
                kk = ",".join(f"{v:.17g}" for v in k)
                subprocess.run([BIN, "plan", "--scenario", str(path), "--planner", "itaug",
                                "--k", kk, "--out", str(out)], check=True,
                               stderr=subprocess.DEVNULL)
                plan = json.loads(out.read_text())["uavs"][0]
                u = sc["uavs"][0]
                w = u["waypoints"][0]
                traj = tau4d.itaug_trajectory(u["start"]["position"], u["start"]["velocity"],
                                              w["position"], w["velocity"], w["time"], k,
                                              plan["t"])
                np.testing.assert_allclose(traj["position"], plan["position"], atol=1e-9)
                np.testing.assert_allclose(traj["velocity"], plan["velocity"], atol=1e-9)

    def test_axis_reaches_its_goal_exactly(self):
        x, v, a, k = tau4d.itaug_axis(1.0, 0.2, 9.0, -0.1, 12.0, 0.4, [0.0, 12.0])
        self.assertEqual(list(x), [1.0, 9.0])
        self.assertAlmostEqual(v[1], -0.1, places=12)
        self.assertEqual(k, 0.4)

    def test_bad_input_raises_value_error_with_the_cli_message(self):
        with self.assertRaisesRegex(ValueError, r"bad\.json: format"):
            tau4d.parse_scenario('{"format": 1}', "bad.json")
        with self.assertRaisesRegex(ValueError, "planner"):
            tau4d.plan(tau4d.generate("paper", seed=1, index=0), planner="nope")
        with self.assertRaises(ValueError):
            tau4d.itaug_axis(0, 0, 1, 0, -1.0, 0.3, [0.0])

    def test_the_cli_ranges_hold_and_only_value_or_type_errors_are_raised(self):
        nan, inf = float("nan"), float("inf")
        for args in [(nan, 0, 1, 0, 5.0, 0.3), (0, inf, 1, 0, 5.0, 0.3), (0, 0, 1, 0, inf, 0.3),
                     (0, 0, 1, 0, 5.0, nan), (0, 0, 1, 0, 5.0, 0.6), (0, 0, 1, 0, 5.0, 1e-4)]:
            with self.assertRaises(ValueError, msg=str(args)):
                tau4d.itaug_axis(*args, [0.0, 1.0])
        with self.assertRaises(ValueError):
            tau4d.itaug_axis(0, 0, 1, 0, 5.0, 0.3, [nan])
        with self.assertRaises(ValueError):
            tau4d.itaug_trajectory([0, 0, nan], [0, 0, 0], [1, 1, 1], [0, 0, 0], 5.0, [0.3] * 3,
                                   [0.0])
        with self.assertRaises(ValueError):
            tau4d.itaug_trajectory([0, 0, 0], [0, 0, 0], [1, 1, 1], [0, 0, 0], 5.0,
                                   [0.3, nan, 0.3], [0.0])
        sc = tau4d.generate("paper", seed=1, index=0)
        with self.assertRaisesRegex(ValueError, r"k: each must be in \[0.01, 0.5\]"):
            tau4d.plan(sc, k=(1e-4, 1e-4, 1e-4))
        for dt in (nan, -1.0, 0.0, 1e-9):
            with self.assertRaisesRegex(ValueError, "sample_dt", msg=str(dt)):
                tau4d.plan(sc, sample_dt=dt)
        with self.assertRaisesRegex(ValueError, "sample_dt"):
            tau4d.ParallelEnv(scenario=sc, sample_dt=1e-9).reset()
        env = tau4d.ParallelEnv(scenario=sc)
        obs, _ = env.reset()
        with self.assertRaises(TypeError):
            env.step(None)
        with self.assertRaises(ValueError):
            env.step({next(iter(obs)): inf})
        # An embedded scenario that fails validation: ValueError naming the field, as the CLI.
        plan = tau4d.plan(sc)
        plan["r_safe"] = -1.0
        with self.assertRaisesRegex(ValueError, "r_safe"):
            tau4d.verify(plan)

    def test_verify_trusts_nothing_the_plan_says(self):
        sc = tau4d.generate("paper", seed=2, index=1)
        plan = tau4d.plan(sc, planner="itaug")
        self.assertEqual(plan["status"], "ok")
        self.assertTrue(tau4d.verify(plan, sc)["ok"])
        plan["uavs"][1]["position"][-1][2] += 0.3
        report = tau4d.verify(plan, sc)
        self.assertFalse(report["ok"])
        self.assertIn("arrival", {v["kind"] for v in report["violations"]})

    def test_verify_refuses_an_invalid_embedded_scenario_as_the_cli_does(self):
        plan = tau4d.plan(tau4d.generate("paper", seed=3, index=0))
        plan["r_safe"] = -1.0
        with self.assertRaisesRegex(ValueError, r"^<plan>: r_safe: "):
            tau4d.verify(plan)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.plan.json")
            with open(path, "w") as f:
                json.dump(plan, f)
            cli = subprocess.run([BIN, "verify", "--plan", path], capture_output=True,
                                 text=True)
        self.assertEqual(cli.returncode, 2)
        self.assertIn(path + ": r_safe: ", cli.stderr)

    def test_plan_verify_and_env_take_a_scenario_a_path_or_a_dict(self):
        sc = tau4d.generate("paper", seed=6, index=1)
        with tempfile.TemporaryDirectory() as d:
            path = pathlib.Path(d) / "case.json"
            path.write_text(sc.to_json())
            as_dict = json.loads(sc.to_json())
            plans = [tau4d.plan(x) for x in (sc, str(path), path, as_dict)]
            for p in plans[1:]:
                self.assertEqual(p["uavs"][2]["position"], plans[0]["uavs"][2]["position"])
            plan_path = pathlib.Path(d) / "plan.json"
            plan_path.write_text(json.dumps(plans[0]))
            for plan in (plans[0], json.dumps(plans[0]), str(plan_path), plan_path):
                for scenario in (None, sc, path, as_dict):
                    self.assertEqual(tau4d.verify(plan, scenario)["ok"], plans[0]["status"] == "ok")
            env = tau4d.ParallelEnv(scenario=path)
            self.assertEqual(env.possible_agents, list(sc.uav_ids))
            as_dict["r_safe"] = -1
            with self.assertRaisesRegex(ValueError, r"^<dict>: r_safe: "):
                tau4d.plan(as_dict)
        with self.assertRaises(TypeError):
            tau4d.plan(42)

    def test_plan_assigns_goals_as_the_cli_does(self):
        sc = tau4d.generate("swarm", seed=5, index=0, uavs=24)
        plan = tau4d.plan(sc, assign=True)
        self.assertEqual(len(plan["assignment"]), 24)
        with tempfile.TemporaryDirectory() as d:
            case, out = os.path.join(d, "case.json"), os.path.join(d, "plan.json")
            with open(case, "w") as f:
                f.write(sc.to_json())
            subprocess.run([BIN, "plan", "--scenario", case, "--assign", "--out", out],
                           check=True, capture_output=True)
            with open(out) as f:
                cli = json.load(f)
        self.assertEqual(plan["assignment"], cli["assignment"])
        self.assertEqual(plan["uavs"][3]["position"], cli["uavs"][3]["position"])

    def test_smooth_plan_starts_at_rest(self):
        plan = tau4d.plan(tau4d.generate("paper", seed=4, index=0), smooth=True)
        for u in plan["uavs"]:
            self.assertEqual(u["acceleration"][0], [0, 0, 0])

    def test_train_then_plan_with_the_model(self):
        cases = [tau4d.generate("paper", seed=5, index=i) for i in range(2)]
        model = tau4d.train(cases, episodes=3, seed=1)
        again = tau4d.parse_model(model.to_json())
        plan = tau4d.plan(tau4d.generate("paper", seed=5, index=3), planner="maql", model=again)
        self.assertIn(plan["status"], ("ok", "violations"))
        self.assertEqual(plan["planner"], "maql")
        self.assertEqual(plan["decisions"], "one-shot")
        events = tau4d.plan(tau4d.generate("crossing", uavs=4, seed=5), planner="maql", model=again,
                            decisions="event")
        self.assertEqual(events["decisions"], "event")
        self.assertLessEqual(events["metrics"]["arrival_position_error_max"], 1e-6)
        with self.assertRaisesRegex(ValueError, "decisions"):
            tau4d.plan(cases[0], planner="itaug", decisions="event")


    def test_generate_gives_the_cases_of_the_cli(self):
        with tempfile.TemporaryDirectory() as tmp:
            for preset in ("tiled", "crossing", "swarm", "dense", "lattice"):
                out = pathlib.Path(tmp) / preset
                subprocess.run([BIN, "generate", "--preset", preset, "--uavs", "8", "--count", "2",
                                "--seed", "3", "--obstacles", "0", "--out", str(out)], check=True,
                               stderr=subprocess.DEVNULL)
                cli = tau4d.load_scenario(str(sorted(out.iterdir())[1]))
                mine = tau4d.generate(preset, seed=3, index=1, uavs=8, obstacles=0)
                a, b = tau4d.plan(mine)["metrics"], tau4d.plan(cli)["metrics"]
                for key in ("cost_mean", "min_separation", "uav_conflicts", "decisions"):
                    self.assertEqual(a[key], b[key], preset + " " + key)
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / "lattice"
            subprocess.run([BIN, "generate", "--preset", "lattice", "--uavs", "27", "--count", "1",
                            "--seed", "3", "--spacing", "6", "--transform", "shrink", "--out",
                            str(out)], check=True, stderr=subprocess.DEVNULL)
            cli = tau4d.load_scenario(str(next(out.iterdir())))
            mine = tau4d.generate("lattice", seed=3, index=0, uavs=27, spacing=6, transform="shrink")
            self.assertEqual(tau4d.plan(mine)["metrics"]["cost_mean"],
                             tau4d.plan(cli)["metrics"]["cost_mean"])
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / "crossing"
            subprocess.run([BIN, "generate", "--preset", "crossing", "--uavs", "12", "--count", "1",
                            "--seed", "3", "--radius", "30", "--obstacles", "1", "--out", str(out)], check=True,
                           stderr=subprocess.DEVNULL)
            cli = tau4d.load_scenario(str(next(out.iterdir())))
            mine = tau4d.generate("crossing", seed=3, index=0, uavs=12, obstacles=1, radius=30)
            self.assertEqual(tau4d.plan(mine)["metrics"]["cost_mean"],
                             tau4d.plan(cli)["metrics"]["cost_mean"])
        with self.assertRaisesRegex(ValueError, "radius"):
            tau4d.generate("paper", radius=12)
        with self.assertRaisesRegex(ValueError, "transform: must be rotate, shrink, shift or "
                                                "transpose, not 'spin'"):
            tau4d.generate("lattice", uavs=8, transform="spin")
        with self.assertRaisesRegex(ValueError, "spacing: only the lattice preset has it"):
            tau4d.generate("swarm", uavs=8, spacing=5)
        with self.assertRaisesRegex(ValueError, "preset: must be paper, dense, crossing, swarm, "
                                                "tiled, fixedwing or lattice, not 'nope'"):
            tau4d.generate("nope")

    def test_campaign_records_match_the_cli(self):
        records = tau4d.campaign("mixed", count=4, seed=5, planners=("itaug",), threads=1)
        self.assertEqual([r["case"] for r in records], [0, 1, 2, 3])
        for record in records:  # each record's case, planned again by hand
            sc, cls = tau4d.campaign_case("mixed", seed=5, index=record["case"])
            self.assertEqual((sc.name, cls), (record["name"], record["class"]))
            self.assertEqual(tau4d.plan(sc)["metrics"]["cost_mean"], record["cost_mean"])
        with self.assertRaisesRegex(ValueError, "preset: must be paper, dense, crossing or mixed"):
            tau4d.campaign_case("swarm", seed=5, index=0)
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / "r.jsonl"
            subprocess.run([BIN, "campaign", "--preset", "mixed", "--count", "4", "--seed", "5",
                            "--planners", "itaug", "--quiet", "--out", str(out)], check=True,
                           stdout=subprocess.DEVNULL)
            lines = [json.loads(l) for l in out.read_text().splitlines()]
            self.assertIn("campaign", lines[0])  # the identity line: what made the file
            cli = sorted(lines[1:], key=lambda r: r["case"])
        for mine, theirs in zip(records, cli):
            for key in ("name", "class", "exit", "verified", "violations", "cost_mean"):
                self.assertEqual(mine[key], theirs[key], key)
        def strip(rs):
            return [{k: v for k, v in r.items() if k != "plan_seconds"} for r in rs]
        self.assertEqual(strip(tau4d.campaign("mixed", count=4, seed=5, threads=2)), strip(records))


class EnvTest(unittest.TestCase):
    def test_fixed_k_equals_plan_itaug(self):
        for index in range(3):
            sc = tau4d.generate("paper", seed=6, index=index)
            env = tau4d.ParallelEnv(scenario=sc)
            obs, infos = env.reset()
            self.assertEqual(sorted(obs), sorted(env.possible_agents))
            rewards = 0.0
            while env.agents:
                obs, r, term, trunc, info = env.step({a: 0.3 for a in obs})
                rewards += sum(r.values())
                for o in obs.values():
                    self.assertEqual(o.shape, (13,))
                    self.assertTrue(np.all(np.isfinite(o)))
            plan = tau4d.plan(sc, planner="itaug", k=(0.3, 0.3, 0.3))
            self.assertEqual(env.metrics()["cost_mean"], plan["metrics"]["cost_mean"])
            # The rewards are the Eq. 13 increments: they sum to minus the total cost.
            self.assertAlmostEqual(-rewards, sum(env.metrics()["cost"]), places=9)

    def test_any_n_and_determinism(self):
        runs = []
        for _ in range(2):
            env = tau4d.ParallelEnv(preset="swarm", seed=3, uavs=40)
            obs, _ = env.reset()
            self.assertEqual(len(env.possible_agents), 40)
            rng = np.random.default_rng(0)
            while env.agents:
                obs, *_ = env.step({a: rng.uniform(0.05, 0.45, 3) for a in obs})
            runs.append(env.metrics()["cost_mean"])
        self.assertEqual(runs[0], runs[1])

    def test_reset_with_a_seed_draws_another_case(self):
        env = tau4d.ParallelEnv(preset="paper", seed=1)
        first, _ = env.reset()
        other, _ = env.reset(seed=2)
        self.assertFalse(all(np.array_equal(first[a], other[a]) for a in first))
        self.assertEqual(env.action_space("uav1").low[0], 0.05)


class DefaultModelTest(unittest.TestCase):
    def test_maql_without_a_model_flies_the_default_with_event_decisions(self):
        if tau4d.default_model() is None:
            self.skipTest("built with -DTAU4D_DEFAULT_MODEL=OFF")
        sc = tau4d.generate("paper", seed=3, index=0)
        plan = tau4d.plan(sc, planner="maql")
        self.assertEqual(plan["decisions"], "event")
        self.assertEqual(plan["status"], "ok")
        named = tau4d.plan(sc, planner="maql", model=tau4d.default_model(), decisions="event")
        self.assertEqual(plan["metrics"]["cost_mean"], named["metrics"]["cost_mean"])


class ParallelApiTest(unittest.TestCase):
    """The properties PettingZoo's parallel_api_test checks, tested without PettingZoo; and that
    test itself where pettingzoo (and gymnasium) are importable."""

    def test_spaces_are_boxes_that_sample_and_contain(self):
        env = tau4d.ParallelEnv(preset="paper", seed=1)
        for agent in env.possible_agents:
            a, o = env.action_space(agent), env.observation_space(agent)
            self.assertIs(a, env.action_space(agent))  # the same object on every call
            self.assertIs(o, env.observation_space(agent))
            self.assertEqual((a.shape, o.shape), ((3,), (13,)))
            self.assertEqual((a.dtype, o.dtype), (np.float64, np.float64))
            self.assertTrue(np.all(a.low == 0.05) and np.all(a.high == 0.45))
            for _ in range(20):
                k = a.sample()
                self.assertTrue(a.contains(k))
            self.assertFalse(a.contains(np.array([0.5, 0.3, 0.3])))
            self.assertFalse(a.contains(np.array([0.3, 0.3])))
        box = tau4d.spaces.Box(0.05, 0.45, (3,))  # the fallback without gymnasium
        box.seed(4)
        first = box.sample()
        box.seed(4)
        np.testing.assert_array_equal(box.sample(), first)
        self.assertTrue(box.contains(first) and first in box)
        self.assertFalse(box.contains(first + 1.0))
        unbounded = tau4d.spaces.Box(-np.inf, np.inf, (13,))
        self.assertTrue(np.all(np.isfinite(unbounded.sample())))

    def test_a_parallel_episode_keeps_the_api_contract(self):
        env = tau4d.ParallelEnv(preset="crossing", seed=2, uavs=6)
        self.assertIs(env.unwrapped, env)
        self.assertIn("rgb_array", env.metadata["render_modes"])
        for reset in range(2):
            obs, infos = env.reset(seed=reset)
            self.assertEqual(set(obs), set(env.agents))
            self.assertEqual(set(infos), set(env.agents))
            self.assertEqual(env.state().shape, (9 * len(env.possible_agents),))
            finished = set()
            while env.agents:
                live = set(env.agents)
                for agent in live:
                    self.assertTrue(env.observation_space(agent).contains(obs[agent]))
                actions = {agent: env.action_space(agent).sample() for agent in live}
                obs, rewards, terms, truncs, infos = env.step(actions)
                for part in (obs, rewards, terms, truncs, infos):
                    self.assertEqual(set(part), live)
                self.assertFalse(set(env.agents) & finished, "an agent came back")
                self.assertTrue(set(env.agents) <= set(env.possible_agents))
                finished |= {a for a, t in terms.items() if t}
                self.assertTrue(all(isinstance(infos[a]["deciding"], bool) for a in env.agents))
            self.assertEqual(finished, set(env.possible_agents))
        env.close()
        self.assertEqual(env.agents, [])

    def test_actions_outside_the_box_are_errors(self):
        env = tau4d.ParallelEnv(preset="paper", seed=1)
        obs, _ = env.reset()
        agent = next(iter(obs))
        for bad in (0.5, [0.3, 0.3, 0.01], float("nan"), [0.3, 0.3]):
            with self.assertRaises(ValueError):
                env.step({agent: bad})

    def test_render_is_none_or_a_frame(self):
        self.assertIsNone(tau4d.ParallelEnv(preset="paper", seed=1).render())
        env = tau4d.ParallelEnv(preset="paper", seed=1, render_mode="rgb_array")
        env.reset()
        frame = env.render()
        self.assertEqual((frame.shape, frame.dtype), ((256, 256, 3), np.uint8))
        blue = np.all(frame == (25, 110, 230), axis=2)
        grey = np.all(frame == (150, 150, 150), axis=2)
        self.assertGreater(blue.sum(), 0)  # the UAVs
        self.assertGreater(grey.sum(), 0)  # the paper case's obstacles
        with self.assertRaises(ValueError):
            tau4d.ParallelEnv(preset="paper", seed=1, render_mode="human")

    def test_pettingzoos_own_parallel_api_test(self):
        try:
            from pettingzoo.test import parallel_api_test
        except ImportError:
            self.skipTest("pettingzoo is not installed (not in Debian 12): its properties are "
                          "tested above")
        parallel_api_test(tau4d.ParallelEnv(preset="paper", seed=1), num_cycles=1000)


class ImportTest(unittest.TestCase):
    def test_the_source_folder_says_what_to_build(self):
        done = subprocess.run([sys.executable, "-c", "import tau4d"], cwd=str(ROOT / "python"),
                              env={"PATH": os.environ.get("PATH", "")}, capture_output=True,
                              text=True, timeout=60)
        self.assertNotEqual(done.returncode, 0)
        self.assertIn("-DTAU4D_PYTHON=ON", done.stderr)
        self.assertNotIn("circular import", done.stderr.splitlines()[-1])


class ExamplesTest(unittest.TestCase):
    def run_example(self, name, *args):
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(pathlib.Path(tau4d.__file__).parents[1]),
                                                          env.get("PYTHONPATH")]))
        done = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / name), *args],
                              env=env, capture_output=True, text=True, timeout=300)
        self.assertEqual(done.returncode, 0, done.stderr)
        return done.stdout

    def test_plan_and_verify(self):
        out = self.run_example("plan_and_verify.py")
        self.assertIn("tampered plan verified: False", out)

    def test_random_search(self):
        self.assertIn("held-out mean cost", self.run_example("random_search.py", "--samples", "6"))


if __name__ == "__main__":
    unittest.main()
