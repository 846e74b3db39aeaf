#!/usr/bin/env python3
"""Run the closed loop frame by frame and plot each fixation's vergence error and depth error.

    PYTHONPATH=build/release/python python3 examples/python/closed_loop_vergence_error.py [--out F.png]
"""
import argparse

import matplotlib.pyplot as plt

import smart


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=smart.default_scene())
    parser.add_argument("--fixations", type=int, default=5)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", help="write the figure to this PNG instead of showing it")
    args = parser.parse_args()

    loop = smart.ClosedLoop(args.scene, seed=args.seed)
    fixations, rejected, frames = [], 0, 0
    while len(fixations) < args.fixations and frames < 40 * args.fixations:
        for event in loop.step():  # one control frame: grab, saliency, select, track, command
            if event["event"] == "fixation":
                fixations.append(event)
                print(f"fixation {len(fixations)}: {event['gt']['object']} at "
                      f"{event['depth_m']:.3f} m, vergence error "
                      f"{event['gt']['vergence_error_deg']:.2f} deg")
            else:
                rejected += 1
        frames += 1
    print(f"{len(fixations)} fixations, {rejected} rejections in {frames} frames")

    index = range(1, len(fixations) + 1)
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.8))
    a.bar(index, [f["gt"]["vergence_error_deg"] for f in fixations])
    a.set_xlabel("fixation")
    a.set_ylabel("vergence error (deg)")
    a.set_xticks(list(index), [f["gt"]["object"] for f in fixations], rotation=45, ha="right")
    b.plot([f["gt"]["depth_m"] for f in fixations], [f["depth_m"] for f in fixations], "o")
    lim = [0, max([f["gt"]["depth_m"] for f in fixations] + [1.0]) * 1.1]
    b.plot(lim, lim, "k:")
    b.set_xlabel("true depth (m)")
    b.set_ylabel("estimated depth (m)")
    fig.tight_layout()
    if args.out:
        fig.savefig(args.out, dpi=80)
        print("wrote", args.out)
    else:
        plt.show()


if __name__ == "__main__":
    main()
