kind: validation
cases:
	- {sigma: 1, gamma: 1, epsilon: 0.5}
