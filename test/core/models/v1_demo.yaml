# bayes_imitation model: the learned CPT (shared/spec/features.md)
format_version: 1
feature_model:
  name: paper
  cell_count: 180
  parameters:
    beams: 161
    first_beam_deg: -80
    beam_step_deg: 1
    min_valid_range_mm: 20
    max_range_mm: 3995
    cones: 6
    distances: 6
    angles: 30
    distance_clip_mm: 600
units:
  translation: mm/s
  rotation: deg/s
inputs:
  - path: "demo_a.log"
    bytes: 64059
    records: 40
    skipped_no_cell: 0
    skipped_bad: 0
  - path: "demo_b.log"
    bytes: 65202
    records: 40
    skipped_no_cell: 0
    skipped_bad: 0
cells:  # per cell: n, mean and M2 (sum of squared deviations); variance = M2 / n
  - {cell: 0, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 1, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 2, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 3, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 4, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 5, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 6, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 7, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 8, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 9, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 10, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 11, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 12, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 13, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 14, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 15, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 16, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 17, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 18, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 19, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 20, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 21, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 22, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 23, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 24, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 25, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 26, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 27, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 28, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 29, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 30, translation: {n: 3, mean: 2.2800000000000002, m2: 824.3137999999999}, rotation: {n: 3, mean: 14.75, m2: 372.21380000000005}}
  - {cell: 31, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 32, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 33, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 34, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 35, translation: {n: 3, mean: 7.4333333333333336, m2: 28.492466666666658}, rotation: {n: 3, mean: 37.606666666666669, m2: 15.873866666666666}}
  - {cell: 36, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 37, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 38, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 39, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 40, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 41, translation: {n: 2, mean: 1.3699999999999992, m2: 323.59679999999992}, rotation: {n: 2, mean: 51.364999999999995, m2: 0.43244999999999972}}
  - {cell: 42, translation: {n: 1, mean: 3.29, m2: 0}, rotation: {n: 1, mean: 46.759999999999998, m2: 0}}
  - {cell: 43, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 44, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 45, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 46, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 47, translation: {n: 2, mean: 11.26, m2: 95.772800000000004}, rotation: {n: 2, mean: -52.689999999999998, m2: 1.2481999999999973}}
  - {cell: 48, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 49, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 50, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 51, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 52, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 53, translation: {n: 1, mean: 26.670000000000002, m2: 0}, rotation: {n: 1, mean: -42.469999999999999, m2: 0}}
  - {cell: 54, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 55, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 56, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 57, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 58, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 59, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 60, translation: {n: 1, mean: 85.640000000000001, m2: 0}, rotation: {n: 1, mean: 5.1500000000000004, m2: 0}}
  - {cell: 61, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 62, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 63, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 64, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 65, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 66, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 67, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 68, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 69, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 70, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 71, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 72, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 73, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 74, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 75, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 76, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 77, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 78, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 79, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 80, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 81, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 82, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 83, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 84, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 85, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 86, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 87, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 88, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 89, translation: {n: 2, mean: 38.275000000000006, m2: 4513.4500500000004}, rotation: {n: 2, mean: -16.605, m2: 96.744049999999973}}
  - {cell: 90, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 91, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 92, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 93, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 94, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 95, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 96, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 97, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 98, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 99, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 100, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 101, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 102, translation: {n: 1, mean: 97.680000000000007, m2: 0}, rotation: {n: 1, mean: 43.829999999999998, m2: 0}}
  - {cell: 103, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 104, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 105, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 106, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 107, translation: {n: 1, mean: 107.44, m2: 0}, rotation: {n: 1, mean: -46.770000000000003, m2: 0}}
  - {cell: 108, translation: {n: 1, mean: 100.22, m2: 0}, rotation: {n: 1, mean: -40.799999999999997, m2: 0}}
  - {cell: 109, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 110, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 111, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 112, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 113, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 114, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 115, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 116, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 117, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 118, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 119, translation: {n: 2, mean: 121.285, m2: 2032.03125}, rotation: {n: 2, mean: -20.524999999999999, m2: 25.561250000000015}}
  - {cell: 120, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 121, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 122, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 123, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 124, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 125, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 126, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 127, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 128, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 129, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 130, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 131, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 132, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 133, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 134, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 135, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 136, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 137, translation: {n: 2, mean: 212.23500000000001, m2: 39.694049999999969}, rotation: {n: 2, mean: -40.204999999999998, m2: 11.664449999999992}}
  - {cell: 138, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 139, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 140, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 141, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 142, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 143, translation: {n: 1, mean: 191.56, m2: 0}, rotation: {n: 1, mean: -28.899999999999999, m2: 0}}
  - {cell: 144, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 145, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 146, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 147, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 148, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 149, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 150, translation: {n: 7, mean: 385.64428571428573, m2: 6889.8853714285751}, rotation: {n: 7, mean: 1.1714285714285713, m2: 175.84128571428573}}
  - {cell: 151, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 152, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 153, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 154, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 155, translation: {n: 4, mean: 381.89499999999998, m2: 1207.8920999999989}, rotation: {n: 4, mean: 4.4474999999999998, m2: 204.25267500000001}}
  - {cell: 156, translation: {n: 2, mean: 418.08500000000004, m2: 293.06204999999949}, rotation: {n: 2, mean: 2.4100000000000001, m2: 26.645}}
  - {cell: 157, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 158, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 159, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 160, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 161, translation: {n: 3, mean: 391.01999999999998, m2: 25.10340000000016}, rotation: {n: 3, mean: 3.04, m2: 16.455199999999998}}
  - {cell: 162, translation: {n: 8, mean: 364.94, m2: 7564.3780000000052}, rotation: {n: 8, mean: 12.943749999999998, m2: 1507.4043875}}
  - {cell: 163, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 164, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 165, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 166, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 167, translation: {n: 9, mean: 391.06666666666666, m2: 2442.9778000000019}, rotation: {n: 9, mean: -3.3822222222222234, m2: 1301.4363555555558}}
  - {cell: 168, translation: {n: 2, mean: 386.45500000000004, m2: 21.714049999999837}, rotation: {n: 2, mean: -3.3450000000000002, m2: 12.350449999999999}}
  - {cell: 169, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 170, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 171, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 172, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 173, translation: {n: 3, mean: 350.63666666666666, m2: 18302.488466666669}, rotation: {n: 3, mean: -9.5500000000000025, m2: 715.53380000000004}}
  - {cell: 174, translation: {n: 6, mean: 399.67666666666668, m2: 1970.4993333333352}, rotation: {n: 6, mean: -1.5183333333333331, m2: 122.29628333333334}}
  - {cell: 175, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 176, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 177, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 178, translation: {n: 0, mean: 0, m2: 0}, rotation: {n: 0, mean: 0, m2: 0}}
  - {cell: 179, translation: {n: 13, mean: 383.73615384615385, m2: 25194.792707692312}, rotation: {n: 13, mean: -4.4176923076923078, m2: 408.92403076923074}}
