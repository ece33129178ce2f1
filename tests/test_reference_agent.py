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
    assert learned["label"] in {"pronk", "pace", "trot", "bound", "walk", "irregular"}


def test_dacbot_reference_run_keeps_walking_and_slips_less_than_hand_tuned():
    env = gym.make("BioLoco/DACBOT-v0")
    seeds, seconds = (0,), 60.0
    hand = summarise(evaluate_policy("BioLoco/DACBOT-v0", policy_for(env, "hand-tuned"), seeds=seeds, seconds=seconds))
    learned = summarise(
        evaluate_policy("BioLoco/DACBOT-v0", policy_for(env, "ppo_dacbot"), seeds=seeds, seconds=seconds)
    )
    assert learned["fall_rate"] == 0.0 and learned["label"] == "alternating"
    assert learned["walking_speed"] >= 1.2 * hand["walking_speed"]
