"""The plot views (the basis functions, Figure 6.6; the curve, Figure 6.7), their shared base and their items."""
