, exposure_s: 0.01, drop_rate: 0.1}
palette: {bdmoel: {foing: 0.2, flicker: 0.05, exposure_s: 0.01, drop_rate: 0.1}—
dmoel: {fov_potsiion9}
