//! A problem's parameters by name: their values, which are free, and the
//! outputs prescribed as extra rows.

use super::BvpProblem;
use crate::error::SetupError;
use crate::model::Model;

impl<M: Model> BvpProblem<M> {
    /// Parameter names (model parameters, then prescribed output targets).
    pub fn parameter_names(&self) -> &[String] {
        &self.names
    }

    /// All parameter values.
    pub fn parameter_values(&self) -> &[f64] {
        &self.values
    }

    /// Indices of the free parameters.
    pub fn free_parameters(&self) -> &[usize] {
        &self.free
    }

    /// Index of a parameter.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`].
    pub fn index(&self, name: &str) -> Result<usize, SetupError> {
        self.names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| SetupError::UnknownParameter {
                name: name.to_string(),
                known: self.names.join(", "),
            })
    }

    /// Current value of a parameter.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`].
    pub fn get(&self, name: &str) -> Result<f64, SetupError> {
        Ok(self.values[self.index(name)?])
    }

    /// Set a parameter value.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`], [`SetupError::NonFinite`].
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), SetupError> {
        let i = self.index(name)?;
        if !value.is_finite() {
            return Err(SetupError::NonFinite {
                name: name.to_string(),
                value,
            });
        }
        self.values[i] = value;
        Ok(())
    }

    /// Set all parameter values at once (e.g. from a solution).
    pub fn set_values(&mut self, values: &[f64]) {
        self.values.copy_from_slice(values);
    }

    /// Make a parameter an unknown.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`].
    pub fn free(&mut self, name: &str) -> Result<(), SetupError> {
        let i = self.index(name)?;
        if !self.free.contains(&i) {
            self.free.push(i);
        }
        Ok(())
    }

    /// Fix a parameter at its current value.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`].
    pub fn fix(&mut self, name: &str) -> Result<(), SetupError> {
        let i = self.index(name)?;
        self.free.retain(|&j| j != i);
        Ok(())
    }

    /// Prescribe an output: adds the row `output = value` and a parameter
    /// named like the output holding `value`. One more parameter must then
    /// be free.
    ///
    /// # Errors
    /// [`SetupError::UnknownOutput`].
    pub fn prescribe(&mut self, output: &str, value: f64) -> Result<(), SetupError> {
        let outputs = self.model.outputs();
        let which =
            outputs
                .iter()
                .position(|o| o == output)
                .ok_or_else(|| SetupError::UnknownOutput {
                    name: output.to_string(),
                    known: outputs.join(", "),
                })?;
        if let Ok(i) = self.index(output) {
            self.values[i] = value;
            return Ok(());
        }
        self.model.prescribed.push(which);
        self.names.push(output.to_string());
        self.values.push(value);
        Ok(())
    }
}
