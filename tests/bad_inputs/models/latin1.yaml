name: m
landmarks: [hüfte, knee]
