kinelab: 1
name: p
stages:
	- {id: a, use: input.points3d}
