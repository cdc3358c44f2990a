# Colour classes of the blob vision: boxes in YUV (BT.601 YCbCr, full range), 0..255, inclusive.
# Written by `playmaker calibrate-colors`; these defaults fit the standard 2010 colours as the
# simulator's rendered camera draws them (±15 % lighting gradient, 10 % vignette, noise σ = 4).
orange: {enabled: true, y: [70, 235], u: [0, 100], v: [162, 255], min_area_px: 6}
yellow: {enabled: true, y: [150, 255], u: [0, 90], v: [120, 160], min_area_px: 6}
blue: {enabled: true, y: [8, 120], u: [180, 255], v: [60, 150], min_area_px: 6}
pink: {enabled: true, y: [50, 200], u: [165, 255], v: [175, 255], min_area_px: 5}
green: {enabled: true, y: [95, 230], u: [0, 95], v: [0, 60], min_area_px: 5}
