name: m
landmarks: [hip, knee