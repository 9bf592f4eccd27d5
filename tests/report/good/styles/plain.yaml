# A style sheet for the wick test experiment; its keys are the plot layer's (only its
# existence is checked when the experiment loads).
