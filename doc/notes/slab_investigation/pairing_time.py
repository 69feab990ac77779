"""Pairing of the liquid particles against time: python3 pairing_time.py DIR (snap.*.dump of stage 1,
snap2.*.dump of stage 2, written by a copy of in.slab with dump commands; doc/slab.md)"""
import sys, glob, re; sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[3] / "python"))
import numpy as np
from scipy.spatial import cKDTree
from spam_analysis import lammpsio, slab
d = sys.argv[1] if len(sys.argv) > 1 else 'L10dump'
lo,hi=slab.read_box(f'{d}/log.lammps'); L=(hi-lo)[:2]
key=lambda f:int(re.findall(r'\.(\d+)\.dump',f)[0])
files=[(1,f) for f in sorted(glob.glob(f'{d}/snap.*.dump'), key=key)]+[(2,f) for f in sorted(glob.glob(f'{d}/snap2.*.dump'), key=key)]
blocks=lammpsio.read_log(f'{d}/log.lammps')
for stage,f in files:
    s=lammpsio.read_dump(f)[-1]
    x=(np.column_stack([s['x'],s['y']])-lo[:2])%L
    a0=(s['mass'][0]/1.4573)**0.5
    dist,idx=cKDTree(x,boxsize=L).query(x,k=2); nn=dist[:,1]
    bulk=np.abs(x[:,1]+lo[1])<10
    print(f"stage {stage} step {s.timestep:6d}: liquid nearest/a0 median {np.median(nn[bulk])/a0:.3f}, paired (<0.5 a0) {np.mean(nn[bulk]<0.5*a0):.2f}")
