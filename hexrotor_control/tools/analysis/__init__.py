"""What recorded runs and campaigns give: bag metrics tables, figures, campaign outputs, the Foxglove layout."""
