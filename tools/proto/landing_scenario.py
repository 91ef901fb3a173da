"""Writes scenarios/r446/landing_{hohmann,equal_period}.yaml: the powered landing of R-446 Ch. 8
from perilune, flown by the LGC's P63 (docs/descent-guidance.md sections 5-7).

The LEM starts 40 s before perilune on the descent orbit (80 nm circular CSM orbit to a 50,000 ft
perilune, R-446 8.2-8.4; two-body, integrated back from perilune by RK4 at 0.01 s), so SERVICER
has 40 s of navigation before TIG = perilune. The site is on the track, the prototype's central
angle from the ignition point (section 7), placed in the Moon-fixed frame (= MCI at t = 0) so that
it is under that angle at TIG. The LEM weighs the target set's W0 with R-446's ascent stage
(8,835 lb) and staging weight (11,000 lb). The REFSMMAT puts SM X up and SM Z downrange at the
site, so the thrust axis turns about SM Y (the inner gimbal) from retrograde to vertical and the
middle gimbal stays near zero. The CSM is 9.41 / 8.06 deg behind at TIG (section 5).

    .venv/bin/python tools/proto/landing_scenario.py hohmann > scenarios/r446/landing_hohmann.yaml
    .venv/bin/python tools/proto/landing_scenario.py equal_period > scenarios/r446/landing_equal_period.yaml
"""
import math, numpy as np, sys
R=1741.6e3; mu=4.904e12; FT=0.3048; NM=1852.0; w=2.6616995e-6
kind = sys.argv[1] if len(sys.argv)>1 else "hohmann"
rc = R+80*NM; rp = R+50000*FT
if kind=="hohmann":
    a=(rc+rp)/2; W0=26290.3; th=13.8277; zoom=64.66
    brake=dict(r=[5605.4,0,-497.5],v=[-161.79,0,507.25],a=[-0.8728,0,-15.0714],j=-0.032090,te=36.18)
    appr=dict(r=[200,0,0],v=[0,0,0],a=[0,0,0],j=0.002769,te=12.02); behind=9.41
else:
    a=rc; W0=27303.0; th=11.7731; zoom=4.32
    brake=dict(r=[4863.1,0,-4236.0],v=[-189.71,0,503.90],a=[0.3589,0,-14.7470],j=0.009441,te=35.95)
    appr=dict(r=[200,0,0],v=[0,0,0],a=[0,0,0],j=0.003582,te=11.86); behind=8.06
vp=math.sqrt(mu*(2/rp-1/a))
TIG=40.0
# integrate backwards TIG seconds from perilune
def f(y):
    r=y[:3]; return np.concatenate([y[3:], -mu*r/np.linalg.norm(r)**3])
y=np.array([rp,0,0,0,vp,0.0]); h=-0.01
for i in range(int(TIG/0.01)):
    k1=f(y);k2=f(y+h/2*k1);k3=f(y+h/2*k2);k4=f(y+h*k3); y=y+h/6*(k1+2*k2+2*k3+k4)
ths=math.radians(th)-w*TIG   # Moon-fixed angle of the site (fixed = MCI at t=0)
site_lon=math.degrees(ths)
# body: X retrograde (-y at perilune), Z up(+x): columns X=(0,-1,0) Y=(0,0,-1) Z=(1,0,0)
def quat(Mx):
    m=Mx; tr=m[0,0]+m[1,1]+m[2,2]
    qw=math.sqrt(max(0,1+tr))/2; qx=math.copysign(math.sqrt(max(0,1+m[0,0]-m[1,1]-m[2,2]))/2, m[2,1]-m[1,2])
    qy=math.copysign(math.sqrt(max(0,1-m[0,0]+m[1,1]-m[2,2]))/2, m[0,2]-m[2,0]); qz=math.copysign(math.sqrt(max(0,1-m[0,0]-m[1,1]+m[2,2]))/2, m[1,0]-m[0,1])
    return [qw,qx,qy,qz]
ang=math.atan2(y[1],y[0])
rb=np.array([[math.cos(ang),-math.sin(ang),0],[math.sin(ang),math.cos(ang),0],[0,0,1]])
qb=quat(rb@np.array([[0,0,1],[-1,0,0],[0,-1,0]],float))
tl=math.radians(th)  # SM at the site at landing: X up, Z downrange, Y -z
qs=quat(np.array([[math.cos(tl),0,-math.sin(tl)],[math.sin(tl),0,math.cos(tl)],[0,-1,0]],float))
nc=math.sqrt(mu/rc**3); csm_phase=-behind-math.degrees(nc*TIG)
def l(v): return "["+", ".join("%.12f"%x for x in v)+"]"
def tg(d,te): return ("{r_ft: %s, v_fps: %s, a_fps2: %s, j_z_fps3: %.6f, t_end_s: %.2f, t_cgf_s: 20.0}"%(l(d['r']),l(d['v']),l(d['a']),d['j'],te))
title = "Fig. 8.4 (Hohmann)" if kind == "hohmann" else "Fig. 8.12 (equal period)"
print(f"""# R-446 {title}: the powered landing flown by the LGC from perilune to touchdown.
# Written by tools/proto/landing_scenario.py {kind} (its docstring gives the geometry); the target
# set, W0 and ZOOMTIME are docs/descent-guidance.md section 7's. LEADTIME -0.5 s: the bench's
# measured delay from PIPTIME to the pass's commands (0.34 s) plus the DECA's throttle drive.
name: r446_landing_{kind}
description: "R-446 {title}: P63-P66 in the LGC from perilune to touchdown"
seed: 1
duration_s: {TIG+600:.1f}
log: {{periodic_every_n_frames: 100}}
sim:
  profile: r446
  lem:
    initial: state
    site: {{latitude_deg: 0.0, longitude_deg: {site_lon:.9f}, altitude_ft: 0.0}}
    state: {{r_mci_m: {l(y[:3])}, v_mci_mps: {l(y[3:])}}}
    mass: {{ascent_dry_lb: 3900.0, ascent_propellant_lb: 4435.0, rcs_propellant_lb: 500.0, descent_dry_lb: 2165.0, descent_propellant_lb: {W0-11000:.1f}}}
    attitude: {{q_body_to_mci: {l(qb)}}}
  csm:
    enabled: true
    orbit: {{altitude_nm: 80.0, phase_deg: {csm_phase:.6f}}}
lem:
  imu: {{enabled: true, preset: perfect, initial_q_sm_to_mci: {l(qs)}}}
  cdu: {{enabled: true}}
  lgc:
    enabled: true
    programs: [servicer, p63]
    bus: {{require_imu: true, publish_effectors: true, auto_throttle: true}}
    load:
      site_fixed_m: {l([R*math.cos(ths), R*math.sin(ths), 0.0])}
    landing:
      t_ignition_s: {TIG}
      zoom_s: {zoom}
      mass_ignition_lb: {W0}
      braking: {tg(brake,brake['te'])}
      approach: {tg(appr,appr['te'])}
      lead_time_s: -0.5
""")
