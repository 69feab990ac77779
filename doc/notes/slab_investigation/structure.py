"""Near-neighbour structure of final.dump: python3 structure.py DIR [rcut]"""
import sys; sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[3] / "python"))
import numpy as np
from scipy.spatial import cKDTree
from spam_analysis import lammpsio, slab
d=sys.argv[1]
s=lammpsio.read_dump(f'{d}/final.dump')[-1]
lo,hi=slab.read_box(f'{d}/log.lammps'); L=(hi-lo)[:2]
x=(np.column_stack([s['x'],s['y']])-lo[:2])%L
m=s['mass'][0]; a0=(m/1.4573)**0.5
t=cKDTree(x,boxsize=L)
dist,idx=t.query(x,k=2)
nn=dist[:,1]
yy=x[:,1]+lo[1]
bulk=np.abs(yy)<10
vap=np.abs(yy)>40
print(f'{d}: m {m}, lattice spacing {a0:.4f}; liquid |y|<10: {bulk.sum()} atoms')
print('  nearest-neighbour distance / a0, liquid: quantiles 5,25,50,75,95 %:', np.round(np.percentile(nn[bulk]/a0,[5,25,50,75,95]),3))
print('  fraction of liquid atoms with a neighbour closer than 0.5 a0:', np.mean(nn[bulk] < 0.5*a0).round(3))
dv=x[idx[:,1]]-x; dv-=L*np.round(dv/L)
ang=np.degrees(np.arctan2(np.abs(dv[:,1]),np.abs(dv[:,0])))
print('  direction of the nearest neighbour (deg from x), liquid, 0-30/30-60/60-90:', np.histogram(ang[bulk],[0,30,60,90])[0])
print('  vapour |y|>40:', vap.sum(), 'atoms, nearest distance quantiles', np.round(np.percentile(nn[vap],[5,50,95]),3),
      'directions 0-30/30-60/60-90:', np.histogram(ang[vap],[0,30,60,90])[0])
