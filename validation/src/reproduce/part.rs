//! The parts a figure is reproduced in, as enums: which runs, reference
//! files and panels each part has is decided by matching on them.

/// A figure of pull-off tables: F_c against a Tabor parameter, one
/// warm-started sweep per reference file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TableFigure {
    /// Fig 4a: F_c against λ_E.
    Fig4a,
    /// Fig 6a: F_c against λ_T.
    Fig6a,
    /// Fig 7: F_c against λ_p.
    Fig7,
    /// Fig 8a: F_c against λ.
    Fig8a,
}

impl TableFigure {
    /// The label in the report and in file names (`4a`).
    pub fn label(self) -> &'static str {
        match self {
            Self::Fig4a => "4a",
            Self::Fig6a => "6a",
            Self::Fig7 => "7",
            Self::Fig8a => "8a",
        }
    }

    /// The start of its reference files' names.
    pub fn prefix(self) -> &'static str {
        match self {
            Self::Fig4a => "fig4a_Fc_vs_lambdaE",
            Self::Fig6a => "fig6a_Fc_vs_lambdaT",
            Self::Fig7 => "fig7_Fc_vs_lambdap",
            Self::Fig8a => "fig8a_Fc_vs_lambda_",
        }
    }
}

/// A figure of force–displacement panels (b, c).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveFigure {
    /// Fig 4b, 4c: λ_E varied.
    Fig4,
    /// Fig 6b, 6c: λ_T varied at λ_E = 1000.
    Fig6,
}

impl CurveFigure {
    /// The label in the report and in file names (`4`).
    pub fn label(self) -> &'static str {
        match self {
            Self::Fig4 => "4",
            Self::Fig6 => "6",
        }
    }
}

/// One part of a reproduction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// Fig 3: the macro model.
    Macro,
    /// A table figure.
    Table(TableFigure),
    /// A force–displacement figure.
    Curves(CurveFigure),
    /// Fig 5: the membrane at pull-off.
    Profiles,
}
