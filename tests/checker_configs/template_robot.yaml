# A config of the author's for the template robot: three fingers instead of its default two.
fingers: 3
fingertip_radius: 0.04
