kinelab: 1
name: p
name: q
stages: []
