#!/usr/bin/python3
"""Plot inkwell_bench_fur's CSV: image error (RMSE of luminance over white, against the strand
reference) against time, one
line per size and fins setting, each point labelled with its shell count (a Pareto view of the
shell-count knob). Usage: /usr/bin/python3 bench/plot_fur.py fur.csv fur.png
Needs Debian's python3-matplotlib."""
import csv
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_fur.py: needs matplotlib (apt-get install python3-matplotlib)")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1])))
    fig, (ax_err, ax_fill) = plt.subplots(1, 2, figsize=(12, 4.8))
    for size in sorted({(int(r["width"]), int(r["height"])) for r in rows}):
        for fins in (0, 1):
            sel = [r for r in rows if (int(r["width"]), int(r["height"])) == size and int(r["fins"]) == fins]
            if not sel:
                continue
            t = [float(r["total_ms"]) for r in sel]
            e = [float(r["rmse"]) for r in sel]
            label = f"{size[0]}x{size[1]}, fins {'on' if fins else 'off'}"
            ax_err.plot(t, e, marker="o", label=label)
            for r, x, y in zip(sel, t, e):
                ax_err.annotate(r["shells"], (x, y), textcoords="offset points", xytext=(3, 3), fontsize=7)
            if fins == 1:
                shells = [int(r["shells"]) for r in sel]
                ax_fill.plot(shells, [float(r["draw_ms"]) for r in sel], marker="o", label=f"{label}: draws")
                ax_fill.plot(shells, [float(r["floor_ms"]) for r in sel], linestyle="--",
                             label=f"{size[0]}x{size[1]}: fill-rate floor")
    ax_err.set_xscale("log")
    ax_err.set_xlabel("time per frame, ms (llvmpipe)")
    ax_err.set_ylabel("RMSE vs the strands drawn as geometry")
    ax_err.set_title("fur: error against time (labels: shells)")
    ax_err.grid(True, which="both", alpha=0.3)
    ax_err.legend(fontsize=8)
    ax_fill.set_xscale("log", base=2)
    ax_fill.set_yscale("log")
    ax_fill.set_xlabel("shells")
    ax_fill.set_ylabel("ms")
    ax_fill.set_title("shell loop vs one full-screen blended layer per shell")
    ax_fill.grid(True, which="both", alpha=0.3)
    ax_fill.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
    print(f"wrote {sys.argv[2]}")


if __name__ == "__main__":
    main()
