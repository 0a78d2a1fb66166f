name: m
landmarks: [hip, knee, hip]
