#!/usr/bin/env python3
"""Render the head's two eyes on a scene and show the saliency maps with matplotlib.

    PYTHONPATH=build/release/python python3 examples/python/render_and_saliency.py [--out F.png]

Without --out the figure opens in a window (matplotlib's backend); with it, it is written.
"""
import argparse

import matplotlib.pyplot as plt

import smart


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default=smart.default_scene())
    parser.add_argument("--model", default="icos-ica", choices=["ico", "icos", "icos-ica"])
    parser.add_argument("--out", help="write the figure to this PNG instead of showing it")
    args = parser.parse_args()

    head = smart.Head(args.scene)
    head.place([0.05, 0.0, 0.02, -0.02])  # neck pan, neck tilt, left and right eye pan (rad)
    frame = head.render()
    maps = smart.saliency_map(frame["left"]["color"], model=args.model, regions=5)

    fig, axes = plt.subplots(2, 4, figsize=(13, 5.5))
    axes[0, 0].imshow(frame["left"]["color"][..., ::-1])  # BGR -> RGB, a view
    axes[0, 0].set_title("left eye, scan path")
    for r in maps["regions"]:
        axes[0, 0].add_patch(plt.Circle((r["x"], r["y"]), r["radius"], fill=False, color="yellow"))
        axes[0, 0].text(r["x"], r["y"], str(r["rank"]), color="yellow", ha="center", va="center")
    axes[0, 1].imshow(frame["right"]["color"][..., ::-1])
    axes[0, 1].set_title("right eye")
    axes[0, 2].imshow(frame["left"]["depth"], cmap="viridis_r", vmax=3)
    axes[0, 2].set_title("left depth (m)")
    axes[0, 3].imshow(maps["SM"], cmap="inferno")
    axes[0, 3].set_title("saliency map (" + maps["model"] + ")")
    for ax, name in zip(axes[1], ("I", "C", "O", "S")):
        ax.imshow(maps[name], cmap="gray", vmin=0, vmax=1)
        ax.set_title("conspicuity " + name)
    for ax in axes.flat:
        ax.set_axis_off()
    fig.tight_layout()
    if args.out:
        fig.savefig(args.out, dpi=80)
        print("wrote", args.out)
    else:
        plt.show()


if __name__ == "__main__":
    main()
