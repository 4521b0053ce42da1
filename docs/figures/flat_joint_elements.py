#!/usr/bin/env python3
"""Draws docs/figures/flat_joint_elements.svg: the element layout of a flat joint
(theory §3.2) in 2D (N_r = 2 segments) and 3D (N_r = 2 rings x N_alpha = 4 sectors),
with the element numbering of include/rptdem/contact/flat_joint_geometry.hpp, and the
pressure of a partially open unbonded 2D interface (theory §3.4).

Plain Python (no plotting library): run `python3 flat_joint_elements.py` in this folder.
"""
import math

W, H = 960, 430
out = []


def add(s):
    out.append(s)


def text(x, y, s, size=14, anchor="middle", style=""):
    add(f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" text-anchor="{anchor}" '
        f'font-family="sans-serif" {style}>{s}</text>')


def arrow(x1, y1, x2, y2, color="#000", width=1.6):
    add(f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" stroke="{color}" '
        f'stroke-width="{width}" marker-end="url(#arrow)"/>')


add(f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}">')
add('<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" '
    'markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z"/></marker></defs>')
add(f'<rect width="{W}" height="{H}" fill="white"/>')

# ---- Panel (a): 2D, two discs and the interface segment with N_r = 2 elements ----------
cx, cy, r = 170, 215, 80
text(170, 30, "(a) 2D: segment 2R × t, N_r = 2", 16, style='font-weight="bold"')
add(f'<circle cx="{cx - r}" cy="{cy}" r="{r}" fill="#e8eef7" stroke="#446"/>')
add(f'<circle cx="{cx + r}" cy="{cy}" r="{r}" fill="#f7ece8" stroke="#644"/>')
text(cx - r - 10, cy + 45, "piece 1", 13)
text(cx + r + 10, cy + 45, "piece 2", 13)
R = 0.9 * r  # lambda = 0.9 so the segment is visible inside the discs
colors = ["#5b8def", "#ef8d5b"]
for e in range(2):
    y0 = cy + R - e * R
    add(f'<rect x="{cx - 5}" y="{y0 - R:.1f}" width="10" height="{R:.1f}" fill="{colors[e]}" '
        f'stroke="#222"/>')
    add(f'<circle cx="{cx}" cy="{y0 - R / 2:.1f}" r="3" fill="#000"/>')
    text(cx + 28, y0 - R / 2 + 5, f"e = {e}", 13)
arrow(cx, cy, cx + 55, cy)
text(cx + 62, cy - 6, "n", 15, "start", 'font-style="italic"')
arrow(cx, cy, cx, cy - R - 30)
text(cx + 8, cy - R - 26, "t = z × n  (ξ)", 14, "start", 'font-style="italic"')
text(cx - 10, cy + R + 18, "ξ = −R", 12, "end")
text(cx - 10, cy - R + 4, "ξ = +R", 12, "end")
text(170, 385, "L_e = 2R/N_r,  ξ_e = −R + (e + ½) L_e", 13)
text(170, 405, "A = 2Rt,  I = (2/3) t R³", 13)

# ---- Panel (b): 3D face view, N_r = 2 rings x N_alpha = 4 sectors ------------------------
ox, oy, Rd = 490, 215, 140
text(490, 30, "(b) 3D: disc radius R, N_r = 2 × N_α = 4", 16, style='font-weight="bold"')
nr, na = 2, 4
palette = ["#5b8def", "#8fb0f5", "#ef8d5b", "#f5b48f", "#6cc58a", "#a3dcb5", "#c58ad6", "#dcb5e6"]


def pt(rr, th):
    # s to the right, t up (SVG y grows downwards)
    return ox + rr * math.cos(th), oy - rr * math.sin(th)


for i in range(nr):
    r1, r2 = Rd * i / nr, Rd * (i + 1) / nr
    for j in range(na):
        e = i * na + j
        t1, t2 = 2 * math.pi * j / na, 2 * math.pi * (j + 1) / na
        p1, p2, p3, p4 = pt(r2, t1), pt(r2, t2), pt(r1, t2), pt(r1, t1)
        d = (f'M{p1[0]:.1f},{p1[1]:.1f} A{r2:.1f},{r2:.1f} 0 0 0 {p2[0]:.1f},{p2[1]:.1f} '
             f'L{p3[0]:.1f},{p3[1]:.1f} ')
        if r1 > 0:
            d += f'A{r1:.1f},{r1:.1f} 0 0 1 {p4[0]:.1f},{p4[1]:.1f} '
        d += 'Z'
        add(f'<path d="{d}" fill="{palette[e]}" stroke="#222" stroke-width="1.2"/>')
        dth = t2 - t1
        rho = (2 / 3) * (r2 ** 3 - r1 ** 3) / (r2 ** 2 - r1 ** 2) * math.sin(dth / 2) / (dth / 2)
        c = pt(rho, 0.5 * (t1 + t2))
        add(f'<circle cx="{c[0]:.1f}" cy="{c[1]:.1f}" r="3" fill="#000"/>')
        text(c[0], c[1] - 7, f"{e}", 13)
arrow(ox, oy, ox + Rd + 40, oy)
text(ox + Rd + 44, oy + 5, "s", 15, "start", 'font-style="italic"')
arrow(ox, oy, ox, oy - Rd - 22)
text(ox + 8, oy - Rd - 12, "t = n × s", 14, "start", 'font-style="italic"')
text(ox - Rd - 8, oy - Rd + 10, "n out of the page", 12, "start")
text(490, 385, "e = (i−1) N_α + (j−1);  r_i = iR/N_r,  θ ∈ [(j−1)Δθ, jΔθ]", 13)
text(490, 405, "• centroid ρ_e = (2/3)(r_i³−r_{i−1}³)/(r_i²−r_{i−1}²) · sin(Δθ/2)/(Δθ/2)", 13)

# ---- Panel (c): partially open unbonded 2D interface (rocking) --------------------------
bx, by, L = 800, 215, 150  # segment from by + L/2 (xi = -R) to by - L/2 (xi = +R)
text(830, 30, "(c) unbonded, partly open", 16, style='font-weight="bold"')
add(f'<line x1="{bx}" y1="{by + L / 2}" x2="{bx}" y2="{by - L / 2}" stroke="#222" '
    f'stroke-width="3"/>')
add(f'<line x1="{bx - 6}" y1="{by}" x2="{bx + 6}" y2="{by}" stroke="#222" stroke-width="2"/>')
xi0 = -0.2  # opening point, as a fraction of R: compressed for xi > xi0
ys = by - xi0 * L / 2
yt = by - L / 2
pmax = 85
add(f'<path d="M{bx},{ys:.1f} L{bx + pmax},{yt:.1f} L{bx},{yt:.1f} Z" fill="#ef8d5b" '
    f'fill-opacity="0.6" stroke="#a33"/>')
text(bx + 12, yt - 10, "p = k_n max(−g, 0)", 12, "start")
text(bx - 8, ys + 4, "g = 0", 12, "end")
text(bx - 8, by + L / 2, "open (g > 0)", 12, "end")
text(bx - 8, yt + 4, "ξ = R", 12, "end")
text(830, 340, "g(ξ) = g_s − θ_b ξ;  exact integrals on", 13)
text(830, 358, "the compressed part; |M| ≤ F_n R", 13)
text(830, 385, "3D: split Gauss–Legendre in θ,", 13)
text(830, 405, "exact in r (flat_joint_quadrature.hpp)", 13)

add('</svg>')
with open("flat_joint_elements.svg", "w", encoding="utf-8") as f:
    f.write("\n".join(out) + "\n")
