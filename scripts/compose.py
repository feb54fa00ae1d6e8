#!/usr/bin/python3
"""Images side by side in one figure, each with its label: scripts/paper.sh's Fig. 4d (fronts at four times).

    /usr/bin/python3 scripts/compose.py OUT.png TITLE IMAGE... [--labels "L1;L2;..."]

Each image's label is its file name without the extension unless --labels gives them (as many as images,
separated by semicolons: a label may hold commas).
Needs Debian's python3-matplotlib.
"""
import os
import sys


def fail(msg):
    print(msg, file=sys.stderr)
    sys.exit(2)


def main():
    args = sys.argv[1:]
    if not args or args[0] in ("-h", "--help"):
        print(__doc__.strip())
        sys.exit(0 if args else 2)
    labels = None
    if "--labels" in args:
        k = args.index("--labels")
        if k + 1 >= len(args):
            fail("compose.py: --labels needs a list separated by semicolons")
        labels = args[k + 1].split(";")
        del args[k:k + 2]
    if len(args) < 3:
        fail("usage: scripts/compose.py OUT.png TITLE IMAGE... [--labels 'L1;L2;...']")
    out, title, images = args[0], args[1], args[2:]
    if labels is not None and len(labels) != len(images):
        fail("compose.py: --labels has %d labels for %d images" % (len(labels), len(images)))
    missing = [f for f in images if not os.path.exists(f)]
    if missing:
        fail("compose.py: no such image: %s" % ", ".join(missing))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, len(images), figsize=(2 * len(images), 5.6), squeeze=False)
    for i, f in enumerate(images):
        ax[0][i].imshow(plt.imread(f))
        ax[0][i].set_title(labels[i] if labels else os.path.splitext(os.path.basename(f))[0], fontsize=9)
        ax[0][i].axis("off")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
