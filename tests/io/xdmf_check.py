"""The XDMF file of a run describes fields.h5 exactly: every HDF data item
exists with the stated dimensions (what ParaView's reader relies on).
usage: /usr/bin/python3 xdmf_check.py RUN_DIR"""
import sys
import xml.etree.ElementTree as ET

import h5py

run = sys.argv[1]
tree = ET.parse(f"{run}/fields.xmf")
items = 0
with h5py.File(f"{run}/fields.h5", "r") as f:
    for d in tree.iter("DataItem"):
        if d.get("Format") != "HDF":
            continue
        name, path = d.text.strip().split(":")
        assert name == "fields.h5", name
        dims = tuple(int(x) for x in d.get("Dimensions").split())
        assert f[path].shape == dims, (path, f[path].shape, dims)
        items += 1
times = [float(t.get("Value")) for t in tree.iter("Time")]
assert items > 0 and times == sorted(times), (items, times)
print(f"1 passed, 0 failed: {items} HDF data items, {len(times)} snapshots match fields.h5")
