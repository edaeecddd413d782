# The YADE side of bench/peers.sh (YADE 2023.02a, Debian package yade): loads the specimen that
# `kolsky specimen` wrote (spheres.csv, bonds.csv, phases.csv), makes every bond an interaction
# with Kolsky's own values for it (CohFrictPhys kn, ks, normalAdhesion = T R^2, shearAdhesion =
# C R^2, unp = U_0, tan mu_c: docs/model.md section 2 is YADE's CohFrictMat law), squeezes it
# between two frictionless platens, the top one moving at the speed Kolsky's platen moves, with
# Cundall's damping and the time step of the Kolsky run, and times STEPS steps after a warm-up.
# Prints one line of key=value pairs.
#   yade -n -j THREADS -x bench/peers/yade_run.py DIR DIMENSION DT_S STEPS PLATEN_SPEED_M_S DAMPING [RECORD.csv EVERY]
# With RECORD.csv, runs STEPS steps without the warm-up and writes time and the top platen's force
# every EVERY steps instead of timing (bench/yade_conventions.sh).
import csv
import math
import sys
import time

from yade import O, utils
from yade.wrapper import (Bo1_Box_Aabb, Bo1_Sphere_Aabb, CohFrictMat, ForceResetter, Ig2_Box_Sphere_ScGeom6D,
                          Ig2_Sphere_Sphere_ScGeom6D, InsertionSortCollider, InteractionLoop,
                          Ip2_CohFrictMat_CohFrictMat_CohFrictPhys, Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
                          NewtonIntegrator)

folder, dimension, dt, steps, speed, damping = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), \
    float(sys.argv[5]), float(sys.argv[6])


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


materials = {}
stiffest = 0.0
for p in rows(f"{folder}/phases.csv"):
    if not p["E_c_Pa"]:
        continue
    E = float(p["E_c_Pa"])
    stiffest = max(stiffest, E)
    # Two spheres of one phase: YADE's k_n = 2 E R_a R_b / (R_a + R_b) is eq. 3 with E = E_c.
    materials[p["phase"]] = O.materials.append(CohFrictMat(
        young=E, poisson=float(p["nu_c"]), frictionAngle=math.atan(float(p["tan_friction"])),
        normalCohesion=float(p["T_Pa"]), shearCohesion=float(p["C_Pa"]), density=float(p["density_kg_m3"]),
        isCohesive=True, momentRotationLaw=False, fragile=True))
# Platens: a modulus far above the spheres', so that a sphere against one gets k_n = 2 E_c R as on
# Kolsky's plane walls; frictionless (YADE takes the smaller friction angle of the two).
platen_material = O.materials.append(CohFrictMat(young=1e6 * stiffest, poisson=0.0, frictionAngle=0.0,
                                                 density=1.0, isCohesive=False))

axis = 1 if dimension == 2 else 2
lo = [math.inf] * 3
hi = [-math.inf] * 3
for s in rows(f"{folder}/spheres.csv"):
    x = (float(s["x"]), float(s["y"]), float(s["z"]))
    r = float(s["r"])
    b = utils.sphere(x, r, material=materials[s["phase"]])
    if dimension == 2:
        b.state.blockedDOFs = "zXY"  # one layer in the x-y plane, spinning about z
    O.bodies.append(b)
    for k in range(3):
        lo[k] = min(lo[k], x[k] - r)
        hi[k] = max(hi[k], x[k] + r)
spheres = len(O.bodies)

centre = [0.5 * (lo[k] + hi[k]) for k in range(3)]
half = [0.5 * (hi[k] - lo[k]) + 1e-3 for k in range(3)]
thick = 0.5e-3
half[axis] = thick
bottom_centre, top_centre = list(centre), list(centre)
bottom_centre[axis] = lo[axis] - thick
top_centre[axis] = hi[axis] + thick
bottom = O.bodies.append(utils.box(bottom_centre, half, fixed=True, material=platen_material))
top = O.bodies.append(utils.box(top_centre, half, fixed=True, material=platen_material))
velocity = [0.0, 0.0, 0.0]
velocity[axis] = -speed
O.bodies[top].state.vel = velocity

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Box_Sphere_ScGeom6D()],
                    [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=False, setCohesionOnNewContacts=False)],
                    [Law2_ScGeom6D_CohFrictPhys_CohesionMoment()]),
    NewtonIntegrator(damping=damping, gravity=(0, 0, 0)),
]
O.dt = dt

bonds = 0
for bond in rows(f"{folder}/bonds.csv"):
    i = utils.createInteraction(int(bond["i"]), int(bond["j"]))
    p = i.phys
    p.kn, p.ks = float(bond["k_n_N_per_m"]), float(bond["k_s_N_per_m"])
    p.normalAdhesion, p.shearAdhesion = float(bond["tensile_strength_N"]), float(bond["cohesion_N"])
    p.unp = float(bond["U_0_m"])
    p.tangensOfFrictionAngle = float(bond["tan_friction"])
    p.cohesionBroken, p.fragile, p.momentRotationLaw = False, True, False
    bonds += 1

if len(sys.argv) > 8:
    record, every = sys.argv[7], int(sys.argv[8])
    with open(record, "w") as out:
        out.write("step,time_s,top_force_N\n")
        out.write(f"0,0,{abs(O.forces.f(top)[axis]):.10g}\n")
        for k in range(steps // every):
            O.run(every, True)
            out.write(f"{O.iter},{O.time:.10g},{abs(O.forces.f(top)[axis]):.10g}\n")
    print(f"yade spheres={spheres} bonds={bonds} steps={O.iter} recorded={record} interactions={len(O.interactions)}")
    sys.exit(0)

warm = max(10, steps // 20)  # the first collider pass and the caches, outside the timed steps
O.run(warm, True)
start = time.time()
O.run(steps, True)
seconds = time.time() - start
force = abs(O.forces.f(top)[axis])
print(f"yade spheres={spheres} bonds={bonds} steps={steps} seconds={seconds:.6g} "
      f"ns_per_particle_step={1e9 * seconds / (steps * spheres):.6g} top_force_N={force:.6g} "
      f"interactions={len(O.interactions)}")
sys.exit(0)
