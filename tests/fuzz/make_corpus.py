#!/usr/bin/env python3
"""Write the committed seed corpus of the softmotion fuzz harnesses.

    python3 tests/fuzz/make_corpus.py        # rewrites tests/fuzz/corpus/<harness>/

The byte harnesses (fuzz_step1, fuzz_step2, fuzz_sync, fuzz_path, fuzz_pose) decode their
input with tests/fuzz/fuzz_input.hpp: the first byte is the mode (bit 0: exotic
values allowed; step1/step2 bit 1: velocity interface; sync/path: the axis count
and bit 7: a fixed N; pose: (mode >> 1) % 5 the kind of problem), then one selector
byte per choice. Their seeds are the
all-zero input (the most ordinary problem of each kind), one input per mode with
every selector at a fixed value, and fixed-seed pseudo-random inputs of 24 to 160
bytes: libFuzzer mutates from there. fuzz_cli_json gets hand-written problem lines
covering every field of src/cli/problem_json.cpp, valid and invalid.

Deterministic: running it again gives the same files.
"""
import os
import random
import shutil

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")

JSON_SEEDS = [
    '{"id":"rest-to-rest","current_position":[0.0],"target_position":[1.2],"max_velocity":[1.0],'
    '"max_acceleration":[2.0],"max_jerk":[8.0]}',
    '{"id":"general","current_position":[0.1],"current_velocity":[0.3],"current_acceleration":[-0.2],'
    '"target_position":[-1.5],"target_velocity":[0.2],"target_acceleration":[0.4],"max_velocity":[1.0],'
    '"min_velocity":[-0.8],"max_acceleration":[1.5],"min_acceleration":[-1.0],"max_jerk":[3.0]}',
    '{"id":"velocity","control_interface":"velocity","current_position":[0.5],"current_velocity":[0.5],'
    '"target_velocity":[-0.8],"max_velocity":[1.0],"max_acceleration":[1.0],"max_jerk":[2.0]}',
    '{"id":"bad jerk","current_position":[0.0],"target_position":[1.0],"max_velocity":[1.0],'
    '"max_acceleration":[1.0],"max_jerk":[-5.0]}',
    '{"id":"three axes","current_position":[0,0,0],"target_position":[1,-2,0.5],"max_velocity":[1,1,2],'
    '"max_acceleration":[1,2,1],"max_jerk":[4,4,4],"synchronization":"time"}',
    '{"id":"phase","current_position":[0,0,0],"target_position":[1,2,3],"max_velocity":[1,1,1],'
    '"max_acceleration":[1,1,1],"max_jerk":[1,1,1],"synchronization":"phase"}',
    '{"id":"phase norm","current_position":[0,0],"target_position":[3,4],"max_velocity":[1,1],'
    '"max_acceleration":[1,1],"max_jerk":[1,1],"synchronization":"phase","norm_limits":true}',
    '{"id":"norm object","current_position":[0,0],"target_position":[3,4],"max_velocity":[1,1],'
    '"max_acceleration":[1,1],"max_jerk":[1,1],"synchronization":"phase",'
    '"norm_limits":{"max_velocity":0.5,"max_acceleration":0.7,"max_jerk":2}}',
    '{"id":"none","current_position":[0,1],"target_position":[2,-1],"current_velocity":[0.5,0],'
    '"max_velocity":[1,1],"max_acceleration":[1,1],"max_jerk":[1,1],"synchronization":"none",'
    '"minimum_duration":10}',
    '{"id":"if necessary","current_position":[0,1],"target_position":[2,-1],"target_velocity":[0.5,0],'
    '"max_velocity":[1,1],"max_acceleration":[1,1],"max_jerk":[1,1],"synchronization":"time_if_necessary"}',
    '{"id":"discrete","current_position":[0,0],"target_position":[1,2],"max_velocity":[1,1],'
    '"max_acceleration":[1,1],"max_jerk":[1,1],"duration_discretization":"discrete","control_period":0.001}',
    '{"id":"zero period","current_position":[0,0],"target_position":[1,2],"max_velocity":[1,1],'
    '"max_acceleration":[1,1],"max_jerk":[1,1],"duration_discretization":"discrete","control_period":0}',
    '{"id":"per axis","current_position":[0,0],"target_position":[1,2],"target_velocity":[0,0.3],'
    '"max_velocity":[1,1],"max_acceleration":[1,1],"max_jerk":[1,1],"control_interface":["position","velocity"]}',
    '{"id":"path","current_position":[0,0,0],"intermediate_positions":[[0.15,0.15,0]],'
    '"target_position":[0.3,0.3,0.15],"max_velocity":[0.15,0.15,0.15],"max_acceleration":[0.3,0.3,0.3],'
    '"max_jerk":[0.9,0.9,0.9]}',
    '{"id":"path tol","current_position":[0,0],"intermediate_positions":[[1,0],[1,1],[0,1]],'
    '"target_position":[0,0],"max_velocity":[1,1],"max_acceleration":[1,1],"max_jerk":[2,2],'
    '"corner_tolerance":0.01,"stop_at_via":[1]}',
    '{"id":"duplicate via","current_position":[0,0],"intermediate_positions":[[1,1],[1,1]],'
    '"target_position":[2,0],"max_velocity":[1,1],"max_acceleration":[1,1],"max_jerk":[1,1]}',
    '{"id":"empty via","current_position":[0,0],"intermediate_positions":[[]],"target_position":[2,0],'
    '"max_velocity":[1,1],"max_acceleration":[1,1],"max_jerk":[1,1]}',
    '{"id":"mm","current_position":[0],"target_position":[350.5],"max_velocity":[1000],'
    '"max_acceleration":[10000],"max_jerk":[1e7]}',
    '{"id":"far","current_position":[999999999999],"target_position":[-999999999999],"max_velocity":[1e6],'
    '"max_acceleration":[1e6],"max_jerk":[1e9]}',
    '{"id":"too far","current_position":[1e13],"target_position":[0],"max_velocity":[1],'
    '"max_acceleration":[1],"max_jerk":[1]}',
    '{"id":"overflow","current_position":[1e400],"target_position":[0],"max_velocity":[1],'
    '"max_acceleration":[1],"max_jerk":[1]}',
    '{"id":"tiny","current_position":[0],"current_velocity":[1e-15],"target_position":[1e-15],'
    '"max_velocity":[1],"max_acceleration":[1],"max_jerk":[1]}',
    '{"id":"on the border","current_position":[0],"target_position":[1],"target_velocity":[0.5],'
    '"target_acceleration":[-1],"max_velocity":[1],"max_acceleration":[1],"max_jerk":[1]}',
    '{"id":"unholdable","current_position":[0],"target_position":[1],"target_velocity":[0.9],'
    '"target_acceleration":[0.5],"max_velocity":[1],"max_acceleration":[1],"max_jerk":[1]}',
    '{"id":"forward only","current_position":[0],"target_position":[-1],"max_velocity":[1],'
    '"min_velocity":[0],"max_acceleration":[1],"max_jerk":[1]}',
    '{"id":"long","current_position":[0],"target_position":[10000],"max_velocity":[1],'
    '"max_acceleration":[1],"max_jerk":[1],"minimum_duration":7200}',
    '{"id":"mismatch","current_position":[0,0],"target_position":[1],"max_velocity":[1,1],'
    '"max_acceleration":[1,1],"max_jerk":[1,1]}',
    '{"id":"bad option","current_position":[0],"target_position":[1],"max_velocity":[1],'
    '"max_acceleration":[1],"max_jerk":[1],"synchronization":"sometimes"}',
    '{"id":"missing","current_position":[0],"target_position":[1],"max_velocity":[1]}',
    '{"id":{"nested":[1,2]},"current_position":[0],"target_position":[1],"max_velocity":[1],'
    '"max_acceleration":[1],"max_jerk":[1]}',
    '{"current_position":0,"target_position":[1],"max_velocity":[1],"max_acceleration":[1],"max_jerk":[1]}',
    '[1,2,3]',
    '{"current_position":[0],',
    '',
]


def byte_seeds(harness, modes, rng):
    seeds = [bytes(64)]
    for m in modes:
        for fill in (0x00, 0x07, 0x40, 0x99, 0xF3):
            seeds.append(bytes([m]) + bytes([fill]) * 96)
    while len(seeds) < 40:
        n = rng.randint(24, 160)
        seeds.append(bytes([rng.choice(modes)]) + bytes(rng.randrange(256) for _ in range(n)))
    return seeds


def main():
    rng = random.Random(20261220)
    harnesses = {
        "fuzz_step1": [0, 1, 2, 3],
        "fuzz_step2": [0, 1, 2, 3],
        "fuzz_sync": [0, 2, 4, 0x84, 0x8A, 11],  # 2, 3, 4 axes, fixed 3 and 6 axes, exotic 7 axes
        "fuzz_path": [0, 2, 4, 0x84, 10, 3],     # 1, 2, 3 axes, fixed 3, 6 axes, exotic
        # (mode >> 1) % 5: rest to rest, any twist, velocity control, online, pose path;
        # then the same exotic. Last, so that the seeds above stay as they were.
        "fuzz_pose": [0, 2, 4, 6, 8, 1, 3, 5, 7, 9],
    }
    for name, modes in harnesses.items():
        d = os.path.join(ROOT, name)
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        seeds = byte_seeds(name, modes, rng)
        if name == "fuzz_pose":  # longer inputs: a pose problem reads 100-300 selectors
            for _ in range(40):
                n = rng.randint(64, 320)
                seeds.append(bytes([rng.choice(modes)]) + bytes(rng.randrange(256) for _ in range(n)))
        for k, s in enumerate(seeds):
            with open(os.path.join(d, "seed_%02d" % k), "wb") as f:
                f.write(s)
    d = os.path.join(ROOT, "fuzz_cli_json")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for k, line in enumerate(JSON_SEEDS):
        with open(os.path.join(d, "seed_%02d.json" % k), "w") as f:
            f.write(line)


if __name__ == "__main__":
    main()
