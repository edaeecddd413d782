# The YADE side of bench/yade_bond_table.sh (YADE 2023.02a): YADE bonds the spheres of a Kolsky
# sphere list itself (CohFrictMat of each phase of phases.csv, setCohesionNow within 1.005 (R_A + R_B),
# each bond stress-free as placed), scatters every bond's tensile strength by a factor drawn in
# [0.5, 1.5], and writes the specimen back with the snippet of docs/coming-from.md: spheres.csv
# (17 digits; YADE's export.text keeps 6) and bonds.csv with each interaction's own values.
#   yade -n -x bench/peers/yade_bond_table.py SPECIMEN_DIR OUT_DIR
import csv
import math
import random
import sys

from yade import O, utils
from yade.wrapper import (Bo1_Sphere_Aabb, CohFrictMat, ForceResetter, Ig2_Sphere_Sphere_ScGeom6D, InsertionSortCollider,
                          InteractionLoop, Ip2_CohFrictMat_CohFrictMat_CohFrictPhys, Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
                          NewtonIntegrator)

src, out = sys.argv[1], sys.argv[2]


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


material = {}
for p in rows(f"{src}/phases.csv"):
    if p["E_c_Pa"]:
        material[p["phase"]] = O.materials.append(CohFrictMat(
            young=float(p["E_c_Pa"]), poisson=float(p["nu_c"]), frictionAngle=math.atan(float(p["tan_friction"])),
            normalCohesion=float(p["T_Pa"]), shearCohesion=float(p["C_Pa"]), density=float(p["density_kg_m3"]),
            isCohesive=True, fragile=True, momentRotationLaw=False))
phase_of = {m: name for name, m in material.items()}
for s in rows(f"{src}/spheres.csv"):
    O.bodies.append(utils.sphere((float(s["x"]), float(s["y"]), float(s["z"])), float(s["r"]), material=material[s["phase"]]))
reach = 1.005
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=reach)]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=reach)],
                             [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=True)],
                             [Law2_ScGeom6D_CohFrictPhys_CohesionMoment()]),
             NewtonIntegrator(damping=0.0)]
O.dt = 1e-12
O.step()  # makes the interactions and their bonds
random.seed(1)
for I in O.interactions:
    if not I.phys.cohesionBroken:
        I.phys.normalAdhesion *= random.uniform(0.5, 1.5)
        I.phys.unp = I.geom.penetrationDepth  # stress-free as placed (YADE's bonds start at unp = 0)

# The snippet of docs/coming-from.md, with the two files it needs.
interface = {(a, b): phase_of[a] if a == b else "itz" for a in phase_of for b in phase_of}
with open(f"{out}/spheres.csv", "w") as f:
    f.write("x,y,z,r,phase,clump\n")
    for b in O.bodies:
        x = b.state.pos
        f.write(f"{x[0]!r},{x[1]!r},{x[2]!r},{b.shape.radius!r},{phase_of[b.material.id]},-1\n")
with open(f"{out}/bonds.csv", "w") as f:
    f.write("i,j,interface,U_0_m,k_n_N_per_m,k_s_N_per_m,tensile_strength_N,cohesion_N,tan_friction\n")
    for I in O.interactions:
        p = I.phys
        if not p.cohesionBroken:
            mats = (O.bodies[I.id1].material.id, O.bodies[I.id2].material.id)
            f.write(f"{I.id1},{I.id2},{interface[mats]},{p.unp},{p.kn},{p.ks},{p.normalAdhesion},"
                    f"{p.shearAdhesion},{p.tangensOfFrictionAngle}\n")
print("bonds", sum(1 for I in O.interactions if not I.phys.cohesionBroken))
