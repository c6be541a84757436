# Generates src/app/icons/*.svg: 24x24, one stroke colour, one warm accent, one cool accent.
import os
D = os.path.dirname(os.path.abspath(__file__))
S = 'stroke="#33415c" stroke-width="1.5" stroke-linejoin="round" stroke-linecap="round"'
A = "#f2a65a"   # warm accent (plush)
B = "#8fb8de"   # cool accent (view/space)
def dedupe_stroke_width(body):
    # An element given the common style and its own width keeps only its own (SVG forbids repeats).
    import re
    def fix(m):
        tag = m.group(0)
        if tag.count('stroke-width=') > 1:
            tag = re.sub(r' stroke-width="[^"]*"', '', tag, count=1)
        return tag
    return re.sub(r'<[^>]+>', fix, body)
def svg(name, body):
    body = dedupe_stroke_width(body)
    open(os.path.join(D, name + ".svg"), "w").write(
        '<svg xmlns="http://www.w3.org/2000/svg" width="24" height="24" viewBox="0 0 24 24">\n' + body + '\n</svg>\n')
F = "3,8 15,8 15,20 3,20"; BK = "9,3 21,3 21,15 9,15"
faces = {"front": F, "back": BK, "top": "3,8 9,3 21,3 15,8", "right": "15,8 21,3 21,15 15,20",
         "left": "3,8 9,3 9,15 3,20", "bottom": "3,20 9,15 21,15 15,20"}
hidden = {"back", "left", "bottom"}
for n, f in faces.items():
    if n in hidden:
        body = (f'<polygon points="{f}" fill="{A}" stroke="#33415c" stroke-width="1.2" stroke-dasharray="2 1.5"/>'
                f'<polyline points="3,8 9,3 21,3 21,15 15,20 3,20 3,8 15,8 21,3" fill="none" {S}/>'
                f'<line x1="15" y1="8" x2="15" y2="20" {S}/>')
    else:
        body = (f'<polygon points="{f}" fill="{A}" stroke="none"/>'
                f'<polyline points="3,8 9,3 21,3 21,15 15,20 3,20 3,8 15,8 21,3" fill="none" {S}/>'
                f'<line x1="15" y1="8" x2="15" y2="20" {S}/>')
    svg("view_" + n, body)
svg("orbit", f'<ellipse cx="12" cy="12" rx="9" ry="4" fill="none" {S}/><circle cx="12" cy="12" r="3.5" fill="{A}" {S}/>'
             f'<polyline points="17.5,5.5 21,8.2 17.2,9.4" fill="none" {S}/>')
svg("pan", f'<line x1="12" y1="3" x2="12" y2="21" {S}/><line x1="3" y1="12" x2="21" y2="12" {S}/>'
           f'<polyline points="9,6 12,3 15,6" fill="none" {S}/><polyline points="9,18 12,21 15,18" fill="none" {S}/>'
           f'<polyline points="6,9 3,12 6,15" fill="none" {S}/><polyline points="18,9 21,12 18,15" fill="none" {S}/>'
           f'<circle cx="12" cy="12" r="2.2" fill="{A}" {S}/>')
svg("select", f'<polygon points="5,3 5,19 9.5,15 12.5,21.5 15,20.3 12,14 18,14" fill="{A}" {S}/>')
svg("zoom_in", f'<circle cx="10" cy="10" r="6.5" fill="{B}" {S}/><line x1="15" y1="15" x2="21" y2="21" {S} stroke-width="2.5"/>'
               f'<line x1="7" y1="10" x2="13" y2="10" {S}/><line x1="10" y1="7" x2="10" y2="13" {S}/>')
svg("zoom_out", f'<circle cx="10" cy="10" r="6.5" fill="{B}" {S}/><line x1="15" y1="15" x2="21" y2="21" {S} stroke-width="2.5"/>'
                f'<line x1="7" y1="10" x2="13" y2="10" {S}/>')
svg("fit_all", f'<polyline points="3,8 3,3 8,3" fill="none" {S}/><polyline points="16,3 21,3 21,8" fill="none" {S}/>'
               f'<polyline points="3,16 3,21 8,21" fill="none" {S}/><polyline points="16,21 21,21 21,16" fill="none" {S}/>'
               f'<circle cx="12" cy="12" r="5" fill="{A}" {S}/>')
svg("render_shaded", f'<defs><radialGradient id="g" cx="0.35" cy="0.35" r="0.7"><stop offset="0" stop-color="#fff1dc"/>'
                     f'<stop offset="1" stop-color="#d07a2a"/></radialGradient></defs><circle cx="12" cy="12" r="9" fill="url(#g)" {S}/>')
svg("render_wireframe", f'<circle cx="12" cy="12" r="9" fill="none" {S}/><ellipse cx="12" cy="12" rx="9" ry="3.5" fill="none" {S} stroke-width="1"/>'
                        f'<ellipse cx="12" cy="12" rx="3.5" ry="9" fill="none" {S} stroke-width="1"/><line x1="3" y1="12" x2="21" y2="12" {S} stroke-width="1"/>')
svg("render_wire_shaded", f'<defs><radialGradient id="g" cx="0.35" cy="0.35" r="0.7"><stop offset="0" stop-color="#fff1dc"/>'
                          f'<stop offset="1" stop-color="#d07a2a"/></radialGradient></defs><circle cx="12" cy="12" r="9" fill="url(#g)" {S}/>'
                          f'<ellipse cx="12" cy="12" rx="9" ry="3.5" fill="none" {S} stroke-width="1"/><ellipse cx="12" cy="12" rx="3.5" ry="9" fill="none" {S} stroke-width="1"/>')
svg("render_translucent", f'<rect x="2.5" y="4" width="11" height="14" fill="{B}" {S}/>'
                          f'<circle cx="14" cy="12.5" r="7.5" fill="{A}" fill-opacity="0.55" {S}/>')
svg("reference_open", f'<rect x="2.5" y="4" width="19" height="16" rx="1.5" fill="#ffffff" {S}/>'
                      f'<polyline points="4.5,17 9,11 12.5,15 15,12.5 19.5,17" fill="none" {S}/><circle cx="16.5" cy="8" r="1.8" fill="{A}" {S}/>')
svg("reference_show", f'<rect x="2.5" y="4" width="19" height="16" rx="1.5" fill="{B}" {S}/>'
                      f'<path d="M5 12 Q12 5.5 19 12 Q12 18.5 5 12 Z" fill="#ffffff" {S}/><circle cx="12" cy="12" r="2.3" fill="#33415c"/>')
svg("reference_move", f'<rect x="2.5" y="4" width="13" height="11" rx="1.2" fill="{B}" {S}/>'
                      f'<polyline points="5,13 8,9.5 10.5,12 13,10" fill="none" {S} stroke-width="1.1"/>'
                      f'<line x1="14" y1="14" x2="21" y2="21" {S}/><polyline points="17,21 21,21 21,17" fill="none" {S}/>')
svg("sphere", f'<defs><radialGradient id="g" cx="0.35" cy="0.35" r="0.7"><stop offset="0" stop-color="#fff1dc"/>'
              f'<stop offset="1" stop-color="{A}"/></radialGradient></defs><circle cx="12" cy="12" r="9" fill="url(#g)" {S}/>'
              f'<path d="M3 12 Q12 16.5 21 12" fill="none" {S} stroke-width="1"/>')
svg("cylinder", f'<path d="M5 6 L5 18 A7 2.8 0 0 0 19 18 L19 6" fill="{A}" {S}/><ellipse cx="12" cy="6" rx="7" ry="2.8" fill="#fbd3a6" {S}/>')
svg("cube", f'<polygon points="12,2.5 21,7 12,11.5 3,7" fill="#fbd3a6" {S}/><polygon points="3,7 12,11.5 12,21.5 3,17" fill="{A}" {S}/>'
            f'<polygon points="21,7 12,11.5 12,21.5 21,17" fill="#d98a3d" {S}/>')
svg("cone", f'<path d="M12 2.5 L20 18 A8 3 0 0 1 4 18 Z" fill="{A}" {S}/><path d="M4 18 A8 3 0 0 0 20 18" fill="none" {S}/>')
svg("copy", f'<circle cx="9" cy="10" r="6" fill="{A}" {S}/><circle cx="15" cy="14" r="6" fill="#fbd3a6" fill-opacity="0.9" {S}/>'
            f'<line x1="15" y1="11" x2="15" y2="17" {S}/><line x1="12" y1="14" x2="18" y2="14" {S}/>')
svg("delete", f'<path d="M6 7 L7.2 21 L16.8 21 L18 7 Z" fill="{B}" {S}/><line x1="4" y1="7" x2="20" y2="7" {S}/>'
              f'<path d="M9.5 7 L9.5 4 L14.5 4 L14.5 7" fill="none" {S}/><line x1="10" y1="10.5" x2="10.3" y2="18" {S} stroke-width="1.1"/>'
              f'<line x1="14" y1="10.5" x2="13.7" y2="18" {S} stroke-width="1.1"/>')
svg("rotate_ccw", f'<rect x="8" y="8" width="8" height="8" fill="{A}" {S} transform="rotate(-20 12 12)"/>'
                  f'<path d="M19 8.5 A8 8 0 1 0 20 14" fill="none" {S}/><polyline points="15.5,8.8 19.3,8.7 19.6,4.9" fill="none" {S}/>')
svg("rotate_cw", f'<rect x="8" y="8" width="8" height="8" fill="{A}" {S} transform="rotate(20 12 12)"/>'
                 f'<path d="M5 8.5 A8 8 0 1 1 4 14" fill="none" {S}/><polyline points="8.5,8.8 4.7,8.7 4.4,4.9" fill="none" {S}/>')
svg("grow", f'<rect x="8" y="8" width="8" height="8" fill="{A}" {S}/><polyline points="3,7 3,3 7,3" fill="none" {S}/>'
            f'<polyline points="17,21 21,21 21,17" fill="none" {S}/><line x1="3" y1="3" x2="7.5" y2="7.5" {S}/><line x1="21" y1="21" x2="16.5" y2="16.5" {S}/>')
svg("shrink", f'<rect x="3" y="3" width="18" height="18" fill="none" {S} stroke-dasharray="2 2"/><rect x="9" y="9" width="6" height="6" fill="{A}" {S}/>'
              f'<polyline points="5,8 8,8 8,5" fill="none" {S}/><polyline points="19,16 16,16 16,19" fill="none" {S}/>')
svg("palette", f'<path d="M12 3 C6.5 3 3 7 3 11.5 C3 16.5 7 21 11.5 21 C13.5 21 13.8 19.6 13 18.5 C12.2 17.3 13 16 14.5 16 L17 16 C19.5 16 21 14 21 11.5 C21 7 17 3 12 3 Z" fill="#fbe9d4" {S}/>'
               f'<circle cx="7.5" cy="11" r="1.7" fill="#d94f4f"/><circle cx="10" cy="7" r="1.7" fill="#f2c14e"/>'
               f'<circle cx="14.5" cy="7" r="1.7" fill="#4f9bd9"/><circle cx="17.3" cy="11" r="1.7" fill="#5fb36b"/>')
svg("undo", f'<path d="M8 9 L16 9 A5 5 0 0 1 16 19 L10 19" fill="none" {S}/><polyline points="11,5 7,9 11,13" fill="none" {S}/>')
svg("redo", f'<path d="M16 9 L8 9 A5 5 0 0 0 8 19 L14 19" fill="none" {S}/><polyline points="13,5 17,9 13,13" fill="none" {S}/>')
svg("easytoy", f'<circle cx="6.5" cy="6.5" r="3.5" fill="#8a5a2b" {S}/><circle cx="17.5" cy="6.5" r="3.5" fill="#8a5a2b" {S}/>'
               f'<circle cx="12" cy="13" r="8.5" fill="#b07840" {S}/><ellipse cx="12" cy="16" rx="4" ry="3" fill="#e8c89a" {S}/>'
               f'<circle cx="9" cy="11" r="1.1" fill="#33415c"/><circle cx="15" cy="11" r="1.1" fill="#33415c"/>')
svg("sketch", f'<path d="M3 19 C6 10 10 20 13.5 12" fill="none" {S}/>'
              f'<rect x="1.8" y="17.8" width="2.4" height="2.4" fill="#ffffff" {S} stroke-width="1"/>'
              f'<rect x="7.3" y="13.3" width="2.4" height="2.4" fill="#ffffff" {S} stroke-width="1"/>'
              f'<path d="M13.5 12 L19.5 4 L22 6 L16 14 Z" fill="{A}" {S}/><line x1="18" y1="6" x2="20.5" y2="8" {S} stroke-width="1"/>'
              f'<polygon points="13.5,12 16,14 13,15" fill="#33415c"/>')
svg("edit_curve", f'<path d="M12 3.5 C18.5 3.5 21 8 20 13 C19 18.5 15 20.5 11 20.5 C6 20.5 3 17 3.5 12 C4 7 7 3.5 12 3.5 Z" fill="{A}" {S}/>'
                  f'<rect x="10.8" y="2.3" width="2.4" height="2.4" fill="#ffffff" {S} stroke-width="1"/>'
                  f'<rect x="18.8" y="11.8" width="2.4" height="2.4" fill="#ffffff" {S} stroke-width="1"/>'
                  f'<rect x="9.8" y="19.3" width="2.4" height="2.4" fill="#ffffff" {S} stroke-width="1"/>'
                  f'<rect x="2.3" y="10.8" width="2.4" height="2.4" fill="#2973f2" {S} stroke-width="1"/>'
                  f'<ellipse cx="12" cy="12" rx="4" ry="2" fill="#fbd3a6" {S} stroke-width="1"/>')
# Deformation tools (the paper's Figure 6): a bump with its normal arrow, a bent arm at a joint,
# a box with control points around a bulging shape.
svg("deform_disk", f'<path d="M2 19 C7 19 8 9 12 9 C16 9 17 19 22 19" fill="{A}" {S}/>'
                   f'<line x1="12" y1="9" x2="12" y2="2.5" {S}/><polyline points="9.5,5 12,2.5 14.5,5" fill="none" {S}/>'
                   f'<circle cx="12" cy="9" r="1.6" fill="#ffffff" {S} stroke-width="1"/>')
svg("deform_articulate", f'<path d="M4 21 L4 12 A3 3 0 0 1 10 12 L10 21 Z" fill="{A}" {S}/>'
                         f'<path d="M5.5 10.2 L15.5 3 L19 7.5 L9.6 14" fill="{A}" {S}/>'
                         f'<circle cx="7" cy="12" r="1.8" fill="#ffffff" {S} stroke-width="1"/>'
                         f'<path d="M14 14 A7 7 0 0 0 19.5 10.5" fill="none" {S} stroke-dasharray="1.6 1.4"/>'
                         f'<polyline points="17.8,9.6 19.5,10.5 19.6,12.4" fill="none" {S} stroke-width="1.2"/>')
svg("deform_box", f'<rect x="3" y="4" width="18" height="16" fill="none" {S} stroke-dasharray="2 1.5"/>'
                  f'<path d="M7 17 C5 12 7 6.5 12 6.5 C18.5 6.5 19 12 16.5 17 Z" fill="{A}" {S}/>'
                  + "".join(f'<rect x="{x - 1.3}" y="{y - 1.3}" width="2.6" height="2.6" fill="#ffffff" {S} stroke-width="1"/>'
                            for x, y in [(3, 4), (9, 4), (15, 4), (21, 4), (3, 20), (9, 20), (15, 20), (21, 20)]))
# Smoothness tools (issue 5): the lasso, clearing it, and the three operations drawn as what they
# do to a patch of triangles.
svg("lasso", f'<path d="M12 4 C18 4 21 7 20 10.5 C19 14 14 15 10.5 14.5 C6 14 3.5 11.5 4.2 8.5 C5 5.5 8.5 4 12 4 Z" '
             f'fill="{A}" fill-opacity="0.45" stroke-dasharray="2.2 1.6" {S}/>'
             f'<path d="M7.5 13.5 C6.5 16 8 18 10 18.5 C11.5 19 11.5 21 10 21.5" fill="none" {S}/>')
svg("lasso_clear", f'<path d="M12 4 C18 4 21 7 20 10.5 C19 14 14 15 10.5 14.5 C6 14 3.5 11.5 4.2 8.5 C5 5.5 8.5 4 12 4 Z" '
                   f'fill="none" stroke-dasharray="2.2 1.6" {S}/>'
                   f'<line x1="14" y1="15" x2="21" y2="22" stroke="#c0392b" stroke-width="2" stroke-linecap="round"/>'
                   f'<line x1="21" y1="15" x2="14" y2="22" stroke="#c0392b" stroke-width="2" stroke-linecap="round"/>')
svg("simplify", f'<polygon points="3,20 12,4 21,20" fill="{A}" {S}/>'
                f'<line x1="7.5" y1="12" x2="16.5" y2="12" {S} stroke-dasharray="1.5 1.5" stroke-width="1"/>'
                f'<line x1="12" y1="12" x2="12" y2="20" {S} stroke-dasharray="1.5 1.5" stroke-width="1"/>')
svg("smooth", f'<polyline points="3,16 6,9 9,15 12,8 15,14 18,9 21,15" fill="none" stroke="#9aa5b8" stroke-width="1" stroke-linejoin="round"/>'
              f'<path d="M3 15 C7 8 17 8 21 15" fill="none" {S} stroke-width="2"/>'
              f'<circle cx="12" cy="9.8" r="2" fill="{A}" {S}/>')
svg("refine", f'<polygon points="3,20 12,4 21,20" fill="{A}" {S}/>'
              f'<polygon points="7.5,12 16.5,12 12,20" fill="#ffffff" {S} stroke-width="1.2"/>')
# Boolean operations and symmetrization (issue 6).
svg("merge", f'<circle cx="9" cy="12" r="6" fill="{A}" {S}/><circle cx="16" cy="12" r="5" fill="{A}" {S}/>'
             f'<path d="M7 17 Q12 20 17 16" fill="none" stroke="#c03c28" stroke-width="1.6" stroke-linecap="round"/>')
svg("cut", f'<circle cx="12" cy="13" r="8" fill="{A}" {S}/>'
           f'<line x1="2" y1="9" x2="22" y2="9" stroke="#c03c28" stroke-width="1.8" stroke-dasharray="3 1.5"/>')
svg("symmetrize", f'<path d="M12 4 C6 4 4 9 5 13 C6 18 9 20 12 20 Z" fill="{A}" {S}/>'
                  f'<path d="M12 4 C18 4 20 9 19 13 C18 18 15 20 12 20" fill="none" {S} stroke-dasharray="2 1.5"/>'
                  f'<line x1="12" y1="2" x2="12" y2="22" stroke="#c03c28" stroke-width="1.4"/>')
svg("symmetrize_lr", f'<path d="M12 4 C6 4 4 9 5 13 C6 18 9 20 12 20 Z" fill="{A}" {S}/>'
                     f'<path d="M12 4 C18 4 20 9 19 13 C18 18 15 20 12 20 Z" fill="{B}" {S}/>'
                     f'<polyline points="14,12 20,12" fill="none" {S}/><polyline points="18,10 20,12 18,14" fill="none" {S}/>')
# Painting (issue 8): a paint curve with its control points, a brush stroke, a bucket fill, the
# eyedropper, the eraser, the layers, the base colour.
svg("paint_curve", f'<path d="M3 18 C7 6 13 22 21 7" fill="none" stroke="#c0392b" stroke-width="2.6" stroke-linecap="round"/>'
                   f'<polyline points="3,18 8,7 14,20 21,7" fill="none" stroke="#33415c" stroke-width="0.8" stroke-dasharray="1.5 1.2"/>'
                   f'<circle cx="8" cy="7" r="1.6" fill="#ffffff" {S} stroke-width="1"/><circle cx="14" cy="20" r="1.6" fill="#ffffff" {S} stroke-width="1"/>')
svg("paint_stroke", f'<path d="M3 19 C6 14 9 17 12 13 C14 10 17 12 20 8" fill="none" stroke="#c0392b" stroke-width="3" stroke-linecap="round"/>'
                    f'<path d="M15 3 L21 9 L17 11 L13 7 Z" fill="{A}" {S}/>')
svg("paint_fill", f'<path d="M5 10 L12 3 L20 11 L13 18 Z" fill="{A}" {S}/>'
                  f'<path d="M20 13 C21.5 15.5 22 17 20.5 18.2 C19 19.2 17.8 17.6 18.6 16 Z" fill="#c0392b" stroke="#c0392b" stroke-width="1"/>'
                  f'<line x1="4" y1="21" x2="16" y2="21" stroke="#c0392b" stroke-width="2" stroke-linecap="round"/>')
svg("eyedropper", f'<path d="M14.5 5.5 L18.5 9.5 L9 19 L5 20 L6 16 Z" fill="{B}" {S}/>'
                  f'<path d="M15 3.5 C16 2.5 17.5 2.5 18.5 3.5 L20.5 5.5 C21.5 6.5 21.5 8 20.5 9 L19 10.5 L13.5 5 Z" fill="#33415c" stroke="#33415c" stroke-width="1"/>'
                  f'<circle cx="5" cy="20" r="1.5" fill="#c0392b" stroke="none"/>')
svg("eraser", f'<path d="M3 15 L12 6 L19 13 L12 20 L7 20 Z" fill="{A}" {S}/>'
              f'<path d="M12 6 L15 3 L22 10 L19 13 Z" fill="#f4c7c3" {S}/>'
              f'<line x1="12" y1="21" x2="21" y2="21" {S}/>')
svg("paint_layers", f'<polygon points="12,4 21,8.5 12,13 3,8.5" fill="{A}" {S}/>'
                    f'<polyline points="3,12.5 12,17 21,12.5" fill="none" {S}/>'
                    f'<polyline points="3,16.5 12,21 21,16.5" fill="none" {S}/>')
svg("paint_base", f'<path d="M12 3 C17 3 21 6.5 21 11.5 C21 14.5 18.5 15 16.5 15 C14.5 15 14 16.5 14.5 18 C15 20 13.5 21 12 21 C7 21 3 17 3 12 C3 7 7 3 12 3 Z" fill="{A}" {S}/>'
                  f'<circle cx="8" cy="10" r="1.6" fill="#c0392b" stroke="none"/><circle cx="12" cy="7" r="1.6" fill="#4f9bd9" stroke="none"/>'
                  f'<circle cx="16" cy="9.5" r="1.6" fill="#5fb36b" stroke="none"/>')
# Sewing (issue 9): a seam with stitches, the outline split, seams shown, the pattern pieces,
# printing them.
svg("seam", f'<path d="M4 19 C8 8 15 16 20 5" fill="none" stroke="#1a5ac8" stroke-width="2" stroke-dasharray="3 2" stroke-linecap="round"/>'
            f'<circle cx="4" cy="19" r="1.8" fill="{A}" {S} stroke-width="1"/><circle cx="20" cy="5" r="1.8" fill="{A}" {S} stroke-width="1"/>')
svg("seam_outline", f'<ellipse cx="12" cy="12" rx="8" ry="9" fill="{A}" {S}/>'
                    f'<ellipse cx="12" cy="12" rx="8" ry="9" fill="none" stroke="#1a5ac8" stroke-width="1.6" stroke-dasharray="3 2"/>')
svg("seam_joins", f'<circle cx="10" cy="14" r="7.5" fill="{A}" {S}/>'
                  f'<circle cx="17" cy="6.5" r="4.8" fill="{A}" {S}/>'
                  f'<path d="M12.6 7.2 C13.4 10 15.8 11.6 18.8 11" fill="none" stroke="#1a5ac8" stroke-width="1.8" stroke-dasharray="2.5 1.5" stroke-linecap="round"/>')
svg("seam_suggest", f'<ellipse cx="11" cy="13" rx="8" ry="8.5" fill="{A}" {S}/>'
                    f'<path d="M3 13 C7 10 15 10 19 13" fill="none" stroke="#d61ea0" stroke-width="1.6" stroke-dasharray="3 2"/>'
                    f'<path d="M11 4.5 C8.5 8 8.5 18 11 21.5" fill="none" stroke="#d61ea0" stroke-width="1.6" stroke-dasharray="3 2"/>'
                    f'<path d="M19 2 L20 4.5 L22.5 5.5 L20 6.5 L19 9 L18 6.5 L15.5 5.5 L18 4.5 Z" fill="#ffd84a" stroke="#33415c" stroke-width="0.8"/>')
svg("seams_show", f'<path d="M2 12 C6 6 18 6 22 12 C18 18 6 18 2 12 Z" fill="none" {S}/>'
                  f'<circle cx="12" cy="12" r="3" fill="{B}" {S}/>'
                  f'<line x1="4" y1="19" x2="20" y2="19" stroke="#1a5ac8" stroke-width="1.6" stroke-dasharray="3 2"/>')
svg("patterns", f'<path d="M3 5 L10 4 L11 11 L4 13 Z" fill="{A}" {S}/>'
                f'<path d="M13 6 C17 4 21 6 21 10 C21 14 17 15 13 13 Z" fill="{B}" {S}/>'
                f'<path d="M5 16 L19 16 L17 21 L7 21 Z" fill="{A}" {S}/>')
svg("pattern_export", f'<rect x="5" y="3" width="14" height="18" rx="1.5" fill="#ffffff" {S}/>'
                      f'<path d="M8 8 C10 6 14 6 16 8 C17 11 15 15 12 16 C9 15 7 11 8 8 Z" fill="{A}" stroke="#33415c" stroke-width="1" stroke-dasharray="1.6 1.2"/>'
                      f'<line x1="8" y1="19" x2="16" y2="19" {S}/>')
# Any colour…: a colour wheel of six wedges (the colour dialog), apart from the current-colour chip.
import math
wedges = ""
for i, c in enumerate(["#d94f4f", "#f2c14e", "#5fb36b", "#4fc3c9", "#4f9bd9", "#b07cd9"]):
    a0, a1 = math.radians(60 * i - 90), math.radians(60 * (i + 1) - 90)
    x0, y0, x1, y1 = 12 + 8.5 * math.cos(a0), 12 + 8.5 * math.sin(a0), 12 + 8.5 * math.cos(a1), 12 + 8.5 * math.sin(a1)
    wedges += f'<path d="M12 12 L{x0:.2f} {y0:.2f} A8.5 8.5 0 0 1 {x1:.2f} {y1:.2f} Z" fill="{c}" stroke="none"/>'
svg("color_any", wedges + f'<circle cx="12" cy="12" r="8.5" fill="none" {S}/><circle cx="12" cy="12" r="3" fill="#ffffff" {S}/>')
files = sorted(f for f in os.listdir(D) if f.endswith(".svg"))
open(os.path.join(D, "icons.qrc"), "w").write('<RCC>\n  <qresource prefix="/icons">\n' +
    "".join(f'    <file>{f}</file>\n' for f in files) + '  </qresource>\n</RCC>\n')
print(len(files))
