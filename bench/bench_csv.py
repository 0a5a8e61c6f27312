"""What the comparison scripts share: the host's CPU name and the atomic write of a result table."""
import csv
import os


def cpu_model():
    return next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo")
                 if line.startswith("model name")), "?")


def write_rows(out, rows):
    """rows (dicts with the same keys, in column order) to the CSV file out, atomically."""
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(out + ".tmp", out)
