"""The shipped reference agent (agents/ppo_lilibot) against the hand-tuned parameters: issue #4's acceptance."""

import gymnasium as gym

import bioloco_gym  # noqa: F401
from bioloco_gym.rl.evaluation import evaluate_policy, summarise
from bioloco_gym.rl.policies import policy_for

SEEDS = range(5)


def test_reference_agent_walks_faster_than_hand_tuned_without_falls():
    env = gym.make("BioLoco/Lilibot-v0")
    hand = summarise(evaluate_policy("BioLoco/Lilibot-v0", policy_for(env, "hand-tuned"), seeds=SEEDS))
    learned = summarise(evaluate_policy("BioLoco/Lilibot-v0", policy_for(env, "ppo_lilibot"), seeds=SEEDS))
    assert learned["fall_rate"] == 0.0
    assert learned["speed"] >= 1.2 * hand["speed"]
    assert learned["label"] in {"pronk", "pace", "trot", "bound", "walk", "irregular", "no_stepping"}


def test_dacbot_reference_run_keeps_walking_and_slips_less_than_hand_tuned():
    env = gym.make("BioLoco/DACBOT-v0")
    seeds, seconds = (0,), 60.0
    hand = summarise(evaluate_policy("BioLoco/DACBOT-v0", policy_for(env, "hand-tuned"), seeds=seeds, seconds=seconds))
    learned = summarise(
        evaluate_policy("BioLoco/DACBOT-v0", policy_for(env, "ppo_dacbot"), seeds=seeds, seconds=seconds)
    )
    assert learned["fall_rate"] == 0.0 and learned["label"] == "alternating"
    assert learned["walking_speed"] >= 1.2 * hand["walking_speed"]


def test_pneumatic_reference_run_keeps_the_speed_on_less_air():
    # agents/ppo_pneumatic (100 k steps): the reward's power term is the only one it can move on the belt, where the
    # strings hold the torso's speed; measured cost of transport 64 against 101 over 4 seeds (card).
    env = gym.make("BioLoco/PneumaticQuadruped-v0", belt_speed=0.75)
    seeds = (0,)

    def evaluated(name: str) -> dict:
        runs = evaluate_policy("BioLoco/PneumaticQuadruped-v0", policy_for(env, name), seeds=seeds, belt_speed=0.75)
        return summarise(runs)

    hand, learned = evaluated("hand-tuned"), evaluated("ppo_pneumatic")
    assert learned["fall_rate"] == 0.0
    assert learned["speed"] >= 0.95 * hand["speed"]
    assert learned["cost_of_transport"] <= 0.85 * hand["cost_of_transport"]


def test_mlcpg_reference_run_trots_faster_than_hand_tuned_without_falls():
    # agents/ppo_mlcpg (60 k steps): 0.591 against 0.147 m/s over 4 seeds (card); the gait stays the network's trot.
    env = gym.make("BioLoco/MLCPGQuadruped-v0")
    seeds = (0,)
    hand = summarise(evaluate_policy("BioLoco/MLCPGQuadruped-v0", policy_for(env, "hand-tuned"), seeds=seeds))
    learned = summarise(evaluate_policy("BioLoco/MLCPGQuadruped-v0", policy_for(env, "ppo_mlcpg"), seeds=seeds))
    assert learned["fall_rate"] == 0.0 and learned["label"] == "trot"
    assert learned["speed"] >= 2.0 * hand["speed"]


def test_ubot_reference_run_walks_faster_than_hand_tuned_without_falls():
    # agents/ppo_ubot (200 k steps): 0.383 against 0.240 m/s over 4 seeds (card), an irregular gait, no falls.
    env = gym.make("BioLoco/UBot-v0")
    seeds = (0,)
    hand = summarise(evaluate_policy("BioLoco/UBot-v0", policy_for(env, "hand-tuned"), seeds=seeds))
    learned = summarise(evaluate_policy("BioLoco/UBot-v0", policy_for(env, "ppo_ubot"), seeds=seeds))
    assert learned["fall_rate"] == 0.0
    assert learned["speed"] >= 1.3 * hand["speed"]
