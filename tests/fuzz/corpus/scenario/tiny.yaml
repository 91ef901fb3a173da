name: tiny
duration_s: 1
