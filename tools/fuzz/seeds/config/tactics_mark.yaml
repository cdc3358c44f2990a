# mark
# mark (MarkConfig).
distance_m: 0.25                # centre to centre from the marked opponent
